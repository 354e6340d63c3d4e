# Cross-checks: every fast backend against the reference.
weft_add_test(every_hot_path_test LABEL crosscheck SOURCES every_hot_path_test.cpp
  LIBRARIES weft_kernels weft_harness)
# One suite per hot path of hot_paths.def, <name>_crosscheck_test.cpp.
weft_hot_path_sources(WEFT_CROSSCHECK_TESTS <name>_crosscheck_test.cpp)
foreach(source IN LISTS WEFT_CROSSCHECK_TESTS)
  get_filename_component(test_name ${source} NAME_WE)
  weft_add_test(${test_name} LABEL crosscheck SOURCES ${source} LIBRARIES weft_kernels weft_engine weft_harness)
endforeach()
weft_add_test(descriptor_pca_crosscheck_test LABEL crosscheck SOURCES descriptor_pca_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)

# The CLI's own cross-check over every hot path, as a user runs it (more cases run in `make check`).
add_test(NAME weft_check_all COMMAND weft check all --backend all --cases 40 --seed 7)
set_tests_properties(weft_check_all PROPERTIES LABELS crosscheck)
add_test(NAME weft_check_all_500 COMMAND weft check all --backend all --cases 500 --seed 8)
set_tests_properties(weft_check_all_500 PROPERTIES LABELS slow)
