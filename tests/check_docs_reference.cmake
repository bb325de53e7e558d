# Fails when docs/reference.md differs from what `vtr describe --markdown` prints (the reference is
# generated from the parameter declarations; see apps/describe_command.h).
execute_process(COMMAND ${VTR} describe --markdown
                OUTPUT_VARIABLE generated RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "`${VTR} describe --markdown` failed (${result}):\n${errors}")
endif()
set(regenerate "regenerate it with:\n  ${VTR} describe --markdown > ${DOC}\n(from the repository root: build/release/apps/vtr describe --markdown > docs/reference.md)")
if(NOT EXISTS ${DOC})
  message(FATAL_ERROR "${DOC} is missing; ${regenerate}")
endif()
file(READ ${DOC} committed)
if(NOT committed STREQUAL generated)
  message(FATAL_ERROR "${DOC} is out of date (it differs from `vtr describe --markdown`); ${regenerate}")
endif()
message(STATUS "${DOC} matches `vtr describe --markdown`")
