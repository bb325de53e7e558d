cmake_minimum_required(VERSION 3.22)
project(vtr VERSION 0.1.0 DESCRIPTION "Virtual test range for autonomous aerial refueling" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(VTR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VTR_WERROR "Treat warnings as errors" ON)
option(VTR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VTR_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(VTR_BUILD_APPS "Build the vtr command-line program (the tests need it)" ON)
option(VTR_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang; preset fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wshadow=local)  # GCC's spelling; clang has no -Wshadow=local
endif()
add_compile_options(-Wnon-virtual-dtor)
if(VTR_WERROR)
  add_compile_options(-Werror)
endif()
# lld links the ~80 test programs three times faster than the BFD linker (7.5 s against 2.3 s
# for cli_test under ASan); scripts/bootstrap.sh installs it, and the default linker is kept
# where it is missing.
find_program(VTR_LLD ld.lld)
if(VTR_LLD)
  add_link_options(-fuse-ld=lld)
endif()
if(VTR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VTR_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VTR_BUILD_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  # Coverage instrumentation on every library; the fuzz executables link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
# Bullet in double precision (Debian ships both builds; the float64 one keeps world positions exact).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
# Random streams: PCG64 bits (pcg-cpp) and Boost.Random's ziggurat normal, both header-only.
find_package(Boost 1.74 REQUIRED)
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)

include(cmake/VtrTargets.cmake)

add_subdirectory(interfaces)   # flight-side plain types and codecs
add_subdirectory(sensors)
add_subdirectory(perception)   # flight code
add_subdirectory(controllers)  # flight code
add_subdirectory(onboard)      # flight code: the per-frame flight loops and vtr-onboard's host side
add_subdirectory(engine)
add_subdirectory(models)
add_subdirectory(pipelines)    # frames -> flight code -> commands, judged
if(VTR_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(VTR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VTR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VTR_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The flight-code dependency rule of DESIGN.md: fail the configure step if it is ever broken.
vtr_check_flight_code_dependencies(vtr_interfaces vtr_perception vtr_controllers vtr_onboard)
if(TARGET vtr-onboard)
  vtr_check_flight_code_dependencies(vtr-onboard)
endif()
# The tools sit above the simulation core: the core, models and sensors link none of them.
vtr_check_core_links_no_tools(vtr_engine vtr_render vtr_models vtr_sensors)
