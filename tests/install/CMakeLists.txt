# The installed tree works for another CMake project: find_package(weft) and link weft::engine.
add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES LABELS pipeline TIMEOUT 600)
