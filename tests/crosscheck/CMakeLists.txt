# Cross-checks: every fast backend against the reference.
weft_add_test(every_hot_path_test LABEL crosscheck SOURCES every_hot_path_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(integral_crosscheck_test LABEL crosscheck SOURCES integral_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(zhang_suen_crosscheck_test LABEL crosscheck SOURCES zhang_suen_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(normals_crosscheck_test LABEL crosscheck SOURCES normals_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(finddd_crosscheck_test LABEL crosscheck SOURCES finddd_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(descriptor_pca_crosscheck_test LABEL crosscheck SOURCES descriptor_pca_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_harness)
weft_add_test(arf_crosscheck_test LABEL crosscheck SOURCES arf_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_engine weft_harness)

# The CLI's own cross-check over every hot path, as a user runs it (more cases run in `make check`).
add_test(NAME weft_check_all COMMAND weft check all --backend all --cases 40 --seed 7)
set_tests_properties(weft_check_all PROPERTIES LABELS crosscheck)
add_test(NAME weft_check_all_500 COMMAND weft check all --backend all --cases 500 --seed 8)
set_tests_properties(weft_check_all_500 PROPERTIES LABELS slow)
weft_add_test(icp_crosscheck_test LABEL crosscheck SOURCES icp_crosscheck_test.cpp
  LIBRARIES weft_kernels weft_engine weft_harness)
