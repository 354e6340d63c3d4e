# Peer checks: weft against OpenCV, PCL and Embree where they compute the same thing.
weft_add_test(integral_opencv_test LABEL peer SOURCES integral_opencv_test.cpp
  LIBRARIES weft_kernels weft_harness ${OpenCV_LIBS})
weft_add_test(normals_pcl_test LABEL peer SOURCES normals_pcl_test.cpp
  LIBRARIES weft_kernels weft_reference weft_harness weft_io pcl_features)
weft_add_test(zhang_suen_peer_test LABEL peer SOURCES zhang_suen_peer_test.cpp
  LIBRARIES weft_kernels weft_harness weft_io ${OpenCV_LIBS} ${WEFT_OPENCV_XIMGPROC})
weft_add_test(ridge_opencv_test LABEL peer SOURCES ridge_opencv_test.cpp
  LIBRARIES weft_kernels weft_reference weft_harness ${OpenCV_LIBS})
weft_add_test(table_plane_pcl_test LABEL peer SOURCES table_plane_pcl_test.cpp
  LIBRARIES weft_engine weft_harness weft_io pcl_segmentation pcl_sample_consensus)
weft_add_test(icp_pcl_test LABEL peer SOURCES icp_pcl_test.cpp LIBRARIES weft_engine weft_harness)
weft_add_test(arf_rtrees_peer_test LABEL peer SOURCES arf_rtrees_peer_test.cpp
  LIBRARIES weft_kernels weft_harness ${OpenCV_LIBS} ${WEFT_OPENCV_ML})
