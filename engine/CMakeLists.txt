# engine/: perception stages and planners grouped by task (one folder each), the hardware interfaces (robot/)
# and the loops that compose them (tasks/).
add_library(weft_engine
  src/perception/depth_frame.cpp
  src/perception/surface_normal.cpp
  src/perception/table_plane.cpp
  src/robot/garment_robot.cpp
  src/robot/robot_clock.cpp
  src/robot/workspace_box.cpp
  src/pickup/crest_refinement.cpp
  src/pickup/grasp_attempts.cpp
  src/pickup/graspability.cpp
  src/pickup/pile_pickup.cpp
  src/pickup/region_order.cpp
  src/pickup/texture_segmentation.cpp
  src/recognition/arf_inference.cpp
  src/recognition/arf_model.cpp
  src/recognition/arf_training.cpp
  src/recognition/descriptor_clusters.cpp
  src/recognition/grasp_in_view.cpp
  src/recognition/hanging_view.cpp
  src/recognition/mean_curvature.cpp
  src/spreading/contour_alignment.cpp
  src/spreading/contour_matching.cpp
  src/spreading/deformation_windows.cpp
  src/spreading/idsc.cpp
  src/spreading/inner_distance.cpp
  src/spreading/spreading_plan.cpp
  src/spreading/spreading_stroke.cpp
  src/spreading/table_contour.cpp
  src/folding/fold_check.cpp
  src/folding/fold_geometry.cpp
  src/folding/fold_plan.cpp
  src/folding/garment_folding.cpp
  src/folding/garment_outline.cpp
  src/folding/garment_segmentation.cpp
  src/folding/model_fit.cpp
  src/folding/moore_contour.cpp
  src/folding/polygon_model.cpp
  src/folding/polyline_approximation.cpp
  src/registration/exact_closest_points.cpp
  src/registration/fast_sweeping.cpp
  src/registration/mesh_scaling.cpp
  src/registration/nonrigid_registration.cpp
  src/registration/registration.cpp
  src/registration/rigid_icp.cpp
  src/regrasp/ir_scan_refinement.cpp
  src/regrasp/regrasp_objective.cpp
  src/regrasp/regrasp_point.cpp
  src/boundary/boundary_component.cpp
  src/boundary/boundary_criteria.cpp
  src/boundary/boundary_grasp.cpp
  src/boundary/contour_graph.cpp
  src/boundary/contour_polygon.cpp
  src/boundary/edge_cleanup.cpp
  src/boundary/pickup_grasp.cpp
  src/boundary/polygon_distance.cpp
  src/boundary/simple_cycles.cpp
  src/boundary/skeleton_cleanup.cpp
  src/tasks/coat_check.cpp
  src/tasks/frame_capture.cpp
  src/tasks/robot_loop.cpp)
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
