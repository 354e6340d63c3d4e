# Unit tests: one component at a time.
weft_add_test(io_test LABEL unit SOURCES io_test.cpp LIBRARIES weft_io ${PCL_LIBRARIES})
weft_add_test(integral_test LABEL unit SOURCES integral_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(backend_test LABEL unit SOURCES backend_test.cpp LIBRARIES weft_kernels)

# The same process with no OpenCL platform at all: the ICD loader is pointed at an empty vendor folder.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/no_opencl_vendors)
add_executable(no_opencl_test no_opencl_test.cpp)
target_link_libraries(no_opencl_test PRIVATE GTest::gtest GTest::gtest_main weft_kernels)
weft_set_warnings(no_opencl_test)
gtest_discover_tests(no_opencl_test PROPERTIES LABELS unit
  ENVIRONMENT "OCL_ICD_VENDORS=${CMAKE_CURRENT_BINARY_DIR}/no_opencl_vendors")
