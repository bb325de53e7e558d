# The fuzz targets, shared by the libFuzzer build (tests/fuzz/CMakeLists.txt, preset fuzz) and the
# replay of tests/data/fuzz/ in the normal suite (tests/fuzz/replay.cmake).
#   vtr_fuzz_targets                  : the target names
#   vtr_fuzz_target_sources(NAME OUT) : the sources of one target (besides fuzz_support.cc)
#   vtr_fuzz_target_libs(NAME OUT)    : the libraries it links
set(vtr_fuzz_targets fuzz_scenario fuzz_sweep fuzz_mesh fuzz_peregrine fuzz_collect
                     fuzz_vehicle_link)
set(vtr_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})

function(vtr_fuzz_target_sources name out)
  set(sources ${vtr_fuzz_dir}/${name}.cc ${vtr_fuzz_dir}/fuzz_support.cc)
  if(name STREQUAL "fuzz_scenario")
    # builtin_extensions(): what `vtr validate` registers (models, sensors, pipelines).
    list(APPEND sources ${PROJECT_SOURCE_DIR}/apps/scenario_source.cc)
  endif()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

function(vtr_fuzz_target_libs name out)
  if(name STREQUAL "fuzz_scenario")
    set(libs vtr_engine vtr_models vtr_sensors vtr_pipelines)
  elseif(name STREQUAL "fuzz_sweep" OR name STREQUAL "fuzz_collect")
    set(libs vtr_sweep)
  elseif(name STREQUAL "fuzz_mesh")
    set(libs vtr_engine)
  elseif(name STREQUAL "fuzz_peregrine" OR name STREQUAL "fuzz_vehicle_link")
    set(libs vtr_interfaces)
  endif()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

# Compile settings common to both builds.
function(vtr_fuzz_configure target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE VTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
