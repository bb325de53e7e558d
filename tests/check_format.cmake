# Fails when a C++ source differs from what clang-format (with the repo's .clang-format) makes of it.
file(GLOB_RECURSE sources
  ${ROOT}/engine/*.cc ${ROOT}/engine/*.h ${ROOT}/models/*.cc ${ROOT}/models/*.h
  ${ROOT}/sensors/*.cc ${ROOT}/sensors/*.h ${ROOT}/perception/*.cc ${ROOT}/perception/*.h
  ${ROOT}/controllers/*.cc ${ROOT}/controllers/*.h ${ROOT}/apps/*.cc ${ROOT}/apps/*.h
  ${ROOT}/tests/*.cc ${ROOT}/tests/*.h ${ROOT}/bench/*.cc)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${sources}
                RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format differences (run clang-format -i on these files):\n${errors}")
endif()
list(LENGTH sources count)
message(STATUS "${count} files formatted correctly")
