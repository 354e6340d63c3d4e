# engine/: perception stages and planners built on the kernels; the robot loop and its hardware interfaces.
add_library(weft_engine
  src/contour_graph.cpp
  src/depth_frame.cpp
  src/descriptor_clusters.cpp
  src/table_plane.cpp
  src/graspability.cpp
  src/texture_segmentation.cpp
  src/region_order.cpp
  src/workspace_box.cpp
  src/grasp_attempts.cpp
  src/pile_pickup.cpp
  src/robot_clock.cpp
  src/arf_inference.cpp
  src/arf_model.cpp
  src/arf_training.cpp
  src/mean_curvature.cpp
  src/garment_robot.cpp
  src/robot_loop.cpp)
add_library(weft::engine ALIAS weft_engine)
target_include_directories(weft_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_engine PUBLIC weft_kernels PRIVATE weft_reference OpenMP::OpenMP_CXX)
# cv::kmeans clusters dense descriptors (descriptor_clusters.cpp).
target_link_libraries(weft_engine PRIVATE ${OpenCV_LIBS})
weft_set_warnings(weft_engine)
# Texture segmentation: Gabor filters (imgproc) and Felzenszwalb–Huttenlocher (ximgproc).
target_link_libraries(weft_engine PRIVATE ${OpenCV_LIBS} ${WEFT_OPENCV_XIMGPROC})
