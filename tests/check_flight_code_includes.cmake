# Fails if flight code (interfaces/, perception/, controllers/, onboard/, apps/onboard/) includes simulator headers, or
# sensors/ includes perception/ (DESIGN.md: one way only).
file(GLOB_RECURSE sources ${ROOT}/interfaces/*.h ${ROOT}/interfaces/*.cc
                          ${ROOT}/perception/*.h ${ROOT}/perception/*.cc
                          ${ROOT}/controllers/*.h ${ROOT}/controllers/*.cc
                          ${ROOT}/onboard/*.h ${ROOT}/onboard/*.cc
                          ${ROOT}/apps/onboard/*.h ${ROOT}/apps/onboard/*.cc)
set(forbidden "#include[ \t]*[<\"](engine/|models/|sensors/|pipelines/|apps/[a-z_]+\\.h|bench/|btBullet|Bullet|LinearMath|BulletCollision|BulletDynamics|GL/|yaml-cpp|assimp|tiny_gltf)")
set(checked 0)
foreach(file ${sources})
  file(STRINGS ${file} lines REGEX "^[ \t]*#include")
  math(EXPR checked "${checked} + 1")
  foreach(line ${lines})
    if(line MATCHES "${forbidden}")
      message(FATAL_ERROR "${file}: flight code must not include simulator headers: ${line}")
    endif()
  endforeach()
endforeach()
file(GLOB_RECURSE sensor_sources ${ROOT}/sensors/*.h ${ROOT}/sensors/*.cc)
foreach(file ${sensor_sources})
  file(STRINGS ${file} lines REGEX "^[ \t]*#include[ \t]*\"perception/")
  if(lines)
    message(FATAL_ERROR "${file}: sensors/ must not include perception/ (shared pieces live in interfaces/): ${lines}")
  endif()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no flight-code sources found under ${ROOT}")
endif()
message(STATUS "${checked} flight-code files checked")
