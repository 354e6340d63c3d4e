# Unit tests: one component at a time.
weft_add_test(io_test LABEL unit SOURCES io_test.cpp LIBRARIES weft_io ${PCL_LIBRARIES})
weft_add_test(integral_test LABEL unit SOURCES integral_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(normals_test LABEL unit SOURCES normals_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(zhang_suen_test LABEL unit SOURCES zhang_suen_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(normal_edges_test LABEL unit SOURCES normal_edges_test.cpp LIBRARIES weft_kernels)
weft_add_test(contour_graph_test LABEL unit SOURCES contour_graph_test.cpp LIBRARIES weft_engine)
weft_add_test(simple_cycles_test LABEL unit SOURCES simple_cycles_test.cpp LIBRARIES weft_engine)
weft_add_test(boundary_steps_test LABEL unit SOURCES boundary_steps_test.cpp LIBRARIES weft_engine)
weft_add_test(boundary_grasp_test LABEL unit SOURCES boundary_grasp_test.cpp LIBRARIES weft_engine)
weft_add_test(pickup_grasp_test LABEL unit SOURCES pickup_grasp_test.cpp LIBRARIES weft_engine)
weft_add_test(surface_normal_test LABEL unit SOURCES surface_normal_test.cpp LIBRARIES weft_engine)
weft_add_test(folding_pose_test LABEL unit SOURCES folding_pose_test.cpp LIBRARIES weft_engine)
weft_add_test(fold_check_test LABEL unit SOURCES fold_check_test.cpp LIBRARIES weft_engine)
weft_add_test(spreading_test LABEL unit SOURCES spreading_test.cpp LIBRARIES weft_engine OpenMP::OpenMP_CXX)
weft_add_test(finddd_test LABEL unit SOURCES finddd_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(descriptor_pca_test LABEL unit SOURCES descriptor_pca_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(descriptor_clusters_test LABEL unit SOURCES descriptor_clusters_test.cpp LIBRARIES weft_engine weft_harness)
weft_add_test(backend_test LABEL unit SOURCES backend_test.cpp LIBRARIES weft_kernels)
# simd_target.hpp is private to kernels/; the test reads which extensions each target checks.
target_include_directories(backend_test PRIVATE ${PROJECT_SOURCE_DIR}/kernels/simd)
weft_add_test(hot_path_entries_test LABEL unit SOURCES hot_path_entries_test.cpp LIBRARIES weft_harness)
weft_add_test(mann_whitney_test LABEL unit SOURCES mann_whitney_test.cpp LIBRARIES weft_harness)
weft_add_test(compare_test LABEL unit SOURCES compare_test.cpp LIBRARIES weft_harness)
weft_add_test(exit_codes_test LABEL unit SOURCES exit_codes_test.cpp LIBRARIES weft_harness)
weft_add_test(trace_test LABEL unit SOURCES trace_test.cpp LIBRARIES weft_kernels nlohmann_json::nlohmann_json)
weft_add_test(stage_timer_test LABEL unit SOURCES stage_timer_test.cpp LIBRARIES weft_core)

# The same process with no OpenCL platform at all: the ICD loader is pointed at an empty vendor folder.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/no_opencl_vendors)
add_executable(no_opencl_test no_opencl_test.cpp)
target_link_libraries(no_opencl_test PRIVATE GTest::gtest GTest::gtest_main weft_kernels)
weft_set_warnings(no_opencl_test)
gtest_discover_tests(no_opencl_test PROPERTIES LABELS unit
  ENVIRONMENT "OCL_ICD_VENDORS=${CMAKE_CURRENT_BINARY_DIR}/no_opencl_vendors")

# hw_emul: procedural garments and the emulated RGB-D camera.
weft_add_test(garment_test LABEL unit SOURCES garment_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(depth_renderer_test LABEL unit SOURCES depth_renderer_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(cloth_test LABEL unit SOURCES cloth_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(dihedral_angle_test LABEL unit SOURCES dihedral_angle_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(ridge_test LABEL unit SOURCES ridge_test.cpp LIBRARIES weft_kernels weft_harness)
weft_add_test(crest_cliff_test LABEL unit SOURCES crest_cliff_test.cpp LIBRARIES weft_engine)
weft_add_test(crest_top_test LABEL unit SOURCES crest_top_test.cpp LIBRARIES weft_engine)
weft_add_test(pile_pickup_test LABEL unit SOURCES pile_pickup_test.cpp LIBRARIES weft_engine weft_harness)
weft_add_test(icp_test LABEL unit SOURCES icp_test.cpp LIBRARIES weft_engine weft_harness)
weft_add_test(regrasp_test LABEL unit SOURCES regrasp_test.cpp LIBRARIES weft_engine weft_hw_emul)
weft_add_test(ir_scan_test LABEL unit SOURCES ir_scan_test.cpp LIBRARIES weft_engine)
weft_add_test(kinematic_arm_test LABEL unit SOURCES kinematic_arm_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(fault_injector_test LABEL unit SOURCES fault_injector_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(workcell_test LABEL unit SOURCES workcell_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(workcell_scenario_test LABEL unit SOURCES workcell_scenario_test.cpp LIBRARIES weft_hw_emul)

# Active Random Forests: layout, traversal definition, model file, training and inference.
weft_add_test(arf_test LABEL unit SOURCES arf_test.cpp LIBRARIES weft_kernels weft_engine weft_harness)
weft_add_test(grasp_in_view_test LABEL unit SOURCES grasp_in_view_test.cpp LIBRARIES weft_engine)
# weft trials: the verdict of an episode, hw_emul's fold truth, and the trial arithmetic (issue 17 parts 0–1).
weft_add_test(episode_verdict_test LABEL unit SOURCES episode_verdict_test.cpp LIBRARIES weft_harness)
weft_add_test(fold_truth_test LABEL unit SOURCES fold_truth_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(trial_statistics_test LABEL unit SOURCES trial_statistics_test.cpp LIBRARIES weft_harness)
# The coat check (seed 004 §V-B, issue 21): hw_emul's cap drop and truth, the loop's hand choice and the
# episode's verdict.
weft_add_test(coat_check_truth_test LABEL unit SOURCES coat_check_truth_test.cpp LIBRARIES weft_hw_emul)
weft_add_test(coat_check_test LABEL unit SOURCES coat_check_test.cpp LIBRARIES weft_harness)
