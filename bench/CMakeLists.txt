find_package(benchmark REQUIRED)

# The cases every rendering benchmark shares: scenes, views and the camera pose.
vtr_library(vtr_bench_scene bench_scene.cc)
target_link_libraries(vtr_bench_scene PUBLIC vtr_engine benchmark::benchmark)

function(vtr_bench name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set(VTR_BENCH_PROGRAMS ${VTR_BENCH_PROGRAMS} ${name} PARENT_SCOPE)
endfunction()

vtr_bench(physics_step_bench vtr_engine vtr_models vtr_sensors vtr_pipelines)
vtr_bench(flash_lidar_bench vtr_sensors vtr_bench_scene)
vtr_bench(camera_bench vtr_sensors vtr_pipelines vtr_models vtr_perception vtr_bench_scene
          opencv_core)
pkg_check_modules(BENCH_OSMESA REQUIRED IMPORTED_TARGET osmesa)
vtr_bench(osmesa_floor_bench vtr_bench_scene PkgConfig::BENCH_OSMESA)

# The peer: MuJoCo's renderer through its OSMesa path, only where libmujoco-dev is installed
# (scripts/bootstrap.sh bench, which bench/run calls, installs it).
find_package(mujoco QUIET)
if(mujoco_FOUND)
  vtr_bench(mujoco_render_bench vtr_bench_scene mujoco::mujoco PkgConfig::BENCH_OSMESA)
  message(STATUS "MuJoCo ${mujoco_VERSION} found: building bench/mujoco_render_bench")
else()
  message(STATUS "MuJoCo not found: bench/mujoco_render_bench is not built")
endif()

vtr_bench(recorder_bench vtr_pipelines)
# The SIL bridge (issue 21): camera -> host -> vehicle-link command on loopback, fps and latency.
vtr_bench(sil_bridge_bench vtr_onboard vtr_sensors)
vtr_bench(whole_run_bench nlohmann_json::nlohmann_json)
target_compile_definitions(whole_run_bench PRIVATE VTR_BINARY="$<TARGET_FILE:vtr>"
                                                   VTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(whole_run_bench vtr)

add_executable(bench_table bench_table.cc)
target_link_libraries(bench_table PRIVATE nlohmann_json::nlohmann_json)

# CI: every program once, one iteration each, then the table (no timing is asserted anywhere).
if(VTR_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND ${PROJECT_SOURCE_DIR}/bench/run --smoke)
  set_tests_properties(bench_smoke PROPERTIES
    ENVIRONMENT "VTR_BUILD_DIR=${PROJECT_BINARY_DIR}"
    LABELS "bench;render"
    COST 500
    PASS_REGULAR_EXPRESSION "Targets \\(issues 7, 14 and 16\\)"
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED|is not built"
    TIMEOUT 600)
endif()
