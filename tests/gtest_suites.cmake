# Registers one ctest test per GoogleTest suite of a test program (run with cmake -P after the
# program is linked; tests/CMakeLists.txt). Each suite runs in one process, with
# --gtest_filter='SUITE.*', instead of one process per case: the merged test programs take
# 0.2-0.6 s of CPU to start (more under the sanitizers), which for the many short unit cases
# cost more than the cases themselves.
#
# In: PROGRAM   the test program
#     OUT       the ctest include file to write
#     LABELS    the tests' labels, separated by ":"
#     RELEASE_ONLY  full GoogleTest names (SUITE.CASE) that get label release-only as well,
#                   separated by ":"; a suite holding some runs them as ctest test
#                   SUITE.release_only and the rest as SUITE
#     WORKDIR   working directory of the tests
#
# Each test's COST (what ctest starts first on a clean build, before it has timings) is its case
# count, times 4 for label render (a rendered case takes about a second).
cmake_minimum_required(VERSION 3.25)
foreach(var PROGRAM OUT WORKDIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "gtest_suites.cmake: ${var} is not set")
  endif()
endforeach()
string(REPLACE ":" ";" labels "${LABELS}")  # written below as ctest's ;-list
string(REPLACE ":" ";" release_only "${RELEASE_ONLY}")

set(listing_json "${OUT}.listing.json")
execute_process(COMMAND "${PROGRAM}" --gtest_list_tests "--gtest_output=json:${listing_json}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT EXISTS "${listing_json}")
  message(FATAL_ERROR "gtest_suites.cmake: '${PROGRAM} --gtest_list_tests' failed (${rc}): ${err}")
endif()
file(READ "${listing_json}" listing)
file(REMOVE "${listing_json}")

# [==[...]==] quotes a name or argument whatever characters it holds.
function(quoted out value)
  set(${out} "[==[${value}]==]" PARENT_SCOPE)
endfunction()

set(script "")
set(suite_names "")
string(JSON suite_count LENGTH "${listing}" testsuites)
math(EXPR last_suite "${suite_count} - 1")
foreach(i RANGE ${last_suite})
  string(JSON suite GET "${listing}" testsuites ${i} name)
  string(JSON case_count LENGTH "${listing}" testsuites ${i} testsuite)
  math(EXPR last_case "${case_count} - 1")
  set(held "")
  foreach(j RANGE ${last_case})
    string(JSON case GET "${listing}" testsuites ${i} testsuite ${j} name)
    if("${suite}.${case}" IN_LIST release_only)
      list(APPEND held "${suite}.${case}")
    endif()
  endforeach()
  list(LENGTH held held_count)
  if(suite IN_LIST suite_names)
    message(FATAL_ERROR "gtest_suites.cmake: suite ${suite} twice in ${PROGRAM}")
  endif()
  list(APPEND suite_names "${suite}")
  set(cost ${case_count})
  if("render" IN_LIST labels)
    math(EXPR cost "${cost} * 4")
  endif()
  quoted(program "${PROGRAM}")
  quoted(workdir "${WORKDIR}")
  if(held_count LESS case_count)
    set(filter "${suite}.*")
    if(held)
      list(JOIN held ":" negative)
      string(APPEND filter "-${negative}")
    endif()
    quoted(name "${suite}")
    quoted(arg "--gtest_filter=${filter}")
    string(APPEND script "add_test(${name} ${program} ${arg})\n"
           "set_tests_properties(${name} PROPERTIES LABELS \"${labels}\" "
           "WORKING_DIRECTORY ${workdir} COST ${cost})\n")
  endif()
  if(held)
    list(JOIN held ":" positive)
    quoted(name "${suite}.release_only")
    quoted(arg "--gtest_filter=${positive}")
    string(APPEND script "add_test(${name} ${program} ${arg})\n"
           "set_tests_properties(${name} PROPERTIES LABELS \"${labels};release-only\" "
           "WORKING_DIRECTORY ${workdir} COST ${held_count})\n")
  endif()
endforeach()
file(WRITE "${OUT}.tmp" "${script}")
file(RENAME "${OUT}.tmp" "${OUT}")
