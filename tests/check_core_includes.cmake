# Fails if the simulation core (engine/ itself and engine/render/), models/ or sensors/ includes
# one of the engine's tools (engine/sweep, dataset, report, plot) or what sits above them
# (pipelines/, apps/, bench/): the tools are built on the core, never the other way round.
file(GLOB core_sources ${ROOT}/engine/*.h ${ROOT}/engine/*.cc)
file(GLOB_RECURSE layer_sources ${ROOT}/engine/render/*.h ${ROOT}/engine/render/*.cc
                                ${ROOT}/models/*.h ${ROOT}/models/*.cc
                                ${ROOT}/sensors/*.h ${ROOT}/sensors/*.cc)
set(forbidden "#include[ \t]*[<\"](engine/sweep/|engine/dataset/|engine/report/|engine/plot/|pipelines/|apps/|bench/|plplot)")
set(checked 0)
foreach(file ${core_sources} ${layer_sources})
  file(STRINGS ${file} lines REGEX "^[ \t]*#include")
  math(EXPR checked "${checked} + 1")
  foreach(line ${lines})
    if(line MATCHES "${forbidden}")
      message(FATAL_ERROR "${file}: the core must not include a tool or what is built on it: ${line}")
    endif()
  endforeach()
endforeach()
if(checked LESS 50)
  message(FATAL_ERROR "only ${checked} core files found under ${ROOT}: the check would prove nothing")
endif()
message(STATUS "${checked} core, model and sensor files checked")
