# Helpers shared by the per-folder CMakeLists.

# vtr_library(NAME SOURCES... ) : a static library whose headers are included as "<folder>/<file>.h".
function(vtr_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY vtr_libraries ${name})
endfunction()

# Precompiled headers for the libraries (VTR_LIBRARY_PCH=OFF: none), given once every folder has
# been read: cmake/pch/simulation_pch.h (the standard library, Eigen, Bullet, yaml-cpp and json) for
# a library that links Bullet, eigen_pch.h for one that links Eigen, std_pch.h otherwise. The
# headers cost 1.1-2.7 CPU-s each per file at -O2 (json 2.7, Eigen/Geometry 2.1, yaml 1.5, Bullet
# 1.1), once per library instead. GCC 12 loses the system-header mark of precompiled libstdc++
# code and then reports its known false -Warray-bounds / -Wstringop-overflow on std::string's
# operator+ (GCC bug 105651) in our files: those two are off for GCC with the PCH (clang keeps its
# -Warray-bounds). -Winvalid-pch with -Werror makes an unusable PCH an error, not a slow build.
# The libraries that get simulation_pch.h share one (REUSE_FROM the first of them): their flags
# differ only in include paths and in macros the header does not read (VTR_VERSION), which both
# compilers accept; each own copy cost 9-13 CPU-s at -O2 and 4-6 under ASan.
option(VTR_LIBRARY_PCH "Precompile the common headers of each vtr library" ON)
function(vtr_precompile_libraries)
  if(NOT VTR_LIBRARY_PCH)
    return()
  endif()
  get_property(libraries GLOBAL PROPERTY vtr_libraries)
  set(simulation_pch_owner "")
  foreach(library ${libraries})
    _vtr_collect_links(${library} links)
    if("PkgConfig::BULLET" IN_LIST links)
      set(header simulation_pch.h)
    elseif("Eigen3::Eigen" IN_LIST links)
      set(header eigen_pch.h)
    else()
      set(header std_pch.h)
    endif()
    if(header STREQUAL "simulation_pch.h" AND simulation_pch_owner)
      target_precompile_headers(${library} REUSE_FROM ${simulation_pch_owner})
    else()
      target_precompile_headers(${library} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/pch/${header})
      if(header STREQUAL "simulation_pch.h")
        set(simulation_pch_owner ${library})
      endif()
    endif()
    target_compile_options(${library} PRIVATE -Winvalid-pch
      $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds -Wno-stringop-overflow>)
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL vtr_precompile_libraries)

# Collects every target reachable through LINK_LIBRARIES / INTERFACE_LINK_LIBRARIES of `target`.
function(_vtr_collect_links target out_var)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    if(TARGET ${current})
      get_target_property(type ${current} TYPE)
      set(props INTERFACE_LINK_LIBRARIES)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        list(APPEND props LINK_LIBRARIES)
      endif()
      foreach(prop ${props})
        get_target_property(links ${current} ${prop})
        if(links)
          foreach(link ${links})
            string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
            list(APPEND queue ${link})
          endforeach()
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

# Fails configuration when one of `targets` can reach a target or library whose name matches
# `forbidden_regex`; `what` names the rule in the message.
function(_vtr_check_unreachable what forbidden_regex why)
  foreach(target ${ARGN})
    _vtr_collect_links(${target} reached)
    foreach(dep ${reached})
      if(dep MATCHES "${forbidden_regex}")
        message(FATAL_ERROR "${what} broken (DESIGN.md): '${target}' links '${dep}'. ${why}")
      endif()
    endforeach()
  endforeach()
endfunction()

# Fails configuration when a flight-code target can reach the simulator or its libraries.
function(vtr_check_flight_code_dependencies)
  _vtr_check_unreachable("Dependency rule"
    "(^vtr_engine$|^vtr_render$|^vtr_models$|^vtr_sensors$|[Bb]ullet|OSMesa|[Oo]smesa|yaml-cpp|assimp|TinyGLTF|^GL$|OpenGL)"
    "perception/ and controllers/ may use only Eigen, OpenCV, a point-cloud library and vtr_interfaces."
    ${ARGN})
endfunction()

# Fails configuration when the simulation core (world, scenario, runner, renderer) or the models
# and sensors built on it can reach one of the engine's tools: sweep, dataset, report, plot.
function(vtr_check_core_links_no_tools)
  _vtr_check_unreachable("Layering"
    "(^vtr_sweep$|^vtr_dataset$|^vtr_report$|^vtr_plot$|[Pp][Ll][Pp][Ll][Oo][Tt])"
    "The tools (engine/sweep, dataset, report, plot) sit above the core; link them from apps/ or pipelines/."
    ${ARGN})
endfunction()
