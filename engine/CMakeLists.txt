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
  src/simple_cycles.cpp
  src/skeleton_cleanup.cpp
  src/edge_cleanup.cpp
  src/boundary_criteria.cpp
  src/contour_polygon.cpp
  src/boundary_component.cpp
  src/boundary_grasp.cpp
  src/pickup_grasp.cpp
  src/mesh_scaling.cpp
  src/fast_sweeping.cpp
  src/exact_closest_points.cpp
  src/rigid_icp.cpp
  src/nonrigid_registration.cpp
  src/registration.cpp
  src/regrasp_objective.cpp
  src/regrasp_point.cpp
  src/ir_scan_refinement.cpp
  src/robot_clock.cpp
  src/arf_inference.cpp
  src/arf_model.cpp
  src/arf_training.cpp
  src/mean_curvature.cpp
  src/garment_robot.cpp
  src/robot_loop.cpp
  src/moore_contour.cpp
  src/polyline_approximation.cpp
  src/garment_segmentation.cpp
  src/garment_outline.cpp
  src/polygon_model.cpp
  src/model_fit.cpp
  src/fold_geometry.cpp
  src/fold_plan.cpp
  src/garment_folding.cpp
  src/table_contour.cpp
  src/inner_distance.cpp
  src/idsc.cpp
  src/contour_matching.cpp
  src/contour_alignment.cpp
  src/deformation_windows.cpp
  src/spreading_stroke.cpp
  src/spreading_plan.cpp)
add_library(weft::engine ALIAS weft_engine)
target_include_directories(weft_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_engine PUBLIC weft_kernels PRIVATE weft_reference OpenMP::OpenMP_CXX)
# cv::kmeans clusters dense descriptors (descriptor_clusters.cpp).
target_link_libraries(weft_engine PRIVATE ${OpenCV_LIBS})
# Embree answers the exact closest-point queries of distance-field registration (exact_closest_points.cpp).
find_package(embree 3 REQUIRED)
target_link_libraries(weft_engine PRIVATE embree OpenMP::OpenMP_CXX)
weft_set_warnings(weft_engine)
# Folding pose estimation: the table colour's Gaussian mixture by cv::ml::EM (garment_segmentation.cpp).
target_link_libraries(weft_engine PRIVATE ${WEFT_OPENCV_ML})
# Texture segmentation: Gabor filters (imgproc) and Felzenszwalb–Huttenlocher (ximgproc).
target_link_libraries(weft_engine PRIVATE ${OpenCV_LIBS} ${WEFT_OPENCV_XIMGPROC})
