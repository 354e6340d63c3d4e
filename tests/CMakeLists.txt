# tests/: one GoogleTest executable per area, labelled so `ctest -L crosscheck` runs one kind.
#   unit: one component on its own; crosscheck: fast backends against the reference; peer: against
#   OpenCV/PCL/Embree; pipeline: stages and commands end to end; slow: long cases, run by `make check`.
include(GoogleTest)

set(WEFT_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH "Real frames recorded by others")

# weft_add_test(NAME LABEL label SOURCES ... [LIBRARIES ...])
# FIXTURE names a ctest fixture the test's cases need (e.g. small_loop_forest, tests/pipeline/CMakeLists.txt).
# COST: a rough run time in seconds. ctest starts the costliest tests first, so that on a clean clone (no
# timings from an earlier run) a long test does not run alone at the end.
function(weft_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;FIXTURE;COST" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE WEFT_TEST_DATA_DIR="${WEFT_TEST_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  weft_set_warnings(${name})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  if(ARG_FIXTURE)
    gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} COST ${ARG_COST} FIXTURES_REQUIRED ${ARG_FIXTURE}
                         DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} COST ${ARG_COST} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(unit)
add_subdirectory(crosscheck)
add_subdirectory(peer)
add_subdirectory(pipeline)
add_subdirectory(install)

# The layering and engine-group include rules (tests/layering/include_rules.cmake says which).
add_test(NAME include_rules
  COMMAND ${CMAKE_COMMAND} -DWEFT_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/include_rules.cmake)
set_tests_properties(include_rules PROPERTIES LABELS unit)
# ... and the rule can fail: a fixture tree whose pick-up source includes the folding group.
add_test(NAME include_rules_reject_a_sibling_group
  COMMAND ${CMAKE_COMMAND} -DWEFT_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/sibling_fixture
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/include_rules.cmake)
set_tests_properties(include_rules_reject_a_sibling_group PROPERTIES LABELS unit WILL_FAIL TRUE)
