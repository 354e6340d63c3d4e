# Peer checks: weft against OpenCV, PCL and Embree where they compute the same thing.
weft_add_test(integral_opencv_test LABEL peer SOURCES integral_opencv_test.cpp
  LIBRARIES weft_kernels weft_harness ${OpenCV_LIBS})
