# harness/: cross-checks, benchmark suites and their reports (weft_harness), and the `weft` CLI.
# Each hot path of hot_paths.def brings its checker, its benchmark suite and its profile workload.
weft_hot_path_sources(WEFT_HARNESS_HOT_PATH_SOURCES check/<name>_check.cpp bench/<name>_bench.cpp
  profile/<name>_workload.cpp)
add_library(weft_harness
  ${WEFT_HARNESS_HOT_PATH_SOURCES}
  check/check.cpp
  check/check_support.cpp
  check/finddd_cases.cpp
  check/normal_cases.cpp
  check/zhang_suen_cases.cpp
  check/ridge_cases.cpp
  check/normal_edge_cases.cpp
  check/icp_cases.cpp
  check/arf_cases.cpp
  arf/arf_dataset.cpp
  arf/arf_evaluation.cpp
  arf/arf_hw_emul_dataset.cpp
  check/random_cases.cpp
  bench/bench.cpp
  bench/bench_results.cpp
  bench/compare.cpp
  bench/cpu_affinity.cpp
  bench/instructions.cpp
  bench/progress_reporter.cpp
  common/depth_input.cpp
  common/exit_codes.cpp
  common/finddd_frame.cpp
  common/pickup_overlay.cpp
  common/progress.cpp
  loop/latency_budgets.cpp
  loop/loop_chart.cpp
  loop/perception_loop.cpp
  loop/perception_stages.cpp
  robot/robot_run.cpp
  robot/garment_knowledge.cpp
  robot/spread_templates.cpp
  trials/coat_check_episode.cpp
  trials/coat_check_report.cpp
  trials/coat_check_trials.cpp
  trials/episode_verdict.cpp
  trials/fold_episode.cpp
  trials/parallel_episodes.cpp
  trials/task_tally.cpp
  trials/trial_json.cpp
  trials/trial_report.cpp
  trials/trial_run.cpp
  report/comparison_chart.cpp
  report/gnuplot.cpp
  report/speedup_chart.cpp
  profile/bandwidth.cpp
  profile/frame_cloud.cpp
  profile/profile.cpp
  bench/mann_whitney.cpp
  bench/pile_pickup_bench.cpp
  bench/boundary_bench.cpp
  bench/finddd_peers_bench.cpp
  bench/finddd_pca_bench.cpp
  bench/arf_rtrees.cpp
  bench/hw_emul_bench.cpp
  bench/icp_registration_case.cpp)
add_library(weft::harness ALIAS weft_harness)
target_include_directories(weft_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(weft_harness
  PUBLIC weft_engine weft_hw_emul
  PRIVATE weft_reference pcl_features benchmark::benchmark nlohmann_json::nlohmann_json ${OpenCV_LIBS})
weft_set_warnings(weft_harness)
target_link_libraries(weft_harness PRIVATE weft_io)
# The latency budgets are data (bench_results/latency_budgets.json), compiled in so `weft loop` needs no files.
set(WEFT_LATENCY_BUDGETS ${PROJECT_SOURCE_DIR}/bench_results/latency_budgets.json)
file(READ ${WEFT_LATENCY_BUDGETS} WEFT_LATENCY_BUDGETS_JSON)
configure_file(loop/latency_budgets_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/latency_budgets_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${WEFT_LATENCY_BUDGETS})
target_sources(weft_harness PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/latency_budgets_data.cpp)
target_compile_definitions(weft_harness PRIVATE WEFT_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_executable(weft
  cli/main.cpp
  cli/backends_command.cpp
  cli/bench_command.cpp
  cli/check_command.cpp
  cli/thin_command.cpp
  cli/pickup_command.cpp
  cli/boundary_command.cpp
  cli/scene_command.cpp
  cli/compare_command.cpp
  cli/loop_command.cpp
  cli/finddd_command.cpp
  cli/profile_command.cpp
  cli/register_command.cpp
  cli/regrasp_command.cpp
  cli/read_surface.cpp
  cli/trace_option.cpp
  cli/arf_command.cpp
  cli/robot_command.cpp
  cli/trials_command.cpp)
target_link_libraries(weft PRIVATE weft_harness weft_hw_emul CLI11::CLI11 nlohmann_json::nlohmann_json)
weft_set_warnings(weft)
# The robot loop's trained forests (harness/robot/garment_knowledge.hpp), trained when their cache files are
# missing (minutes on 2 cores, once per knowledge_data_version); `make run` builds this target.
add_custom_target(loop_forest COMMAND weft arf cache --dir ${CMAKE_BINARY_DIR}/cache
                  COMMENT "weft arf cache: the robot loop's forest" VERBATIM)
add_dependencies(loop_forest weft)

add_executable(weft_benchmarks bench/benchmarks_main.cpp)
target_link_libraries(weft_benchmarks PRIVATE weft_harness benchmark::benchmark)
weft_set_warnings(weft_benchmarks)
# cv::ximgproc::thinning, the peer of the Zhang-Suen benchmarks (zhang_suen_bench.cpp).
target_link_libraries(weft_harness PRIVATE ${WEFT_OPENCV_XIMGPROC})
# pcl::IterativeClosestPoint, the peer of the ICP benchmarks (icp_bench.cpp, icp_registration_case.cpp).
target_link_libraries(weft_harness PRIVATE pcl_registration)
# cv::ml::RTrees, the peer of the ARF benchmarks (arf_bench.cpp, arf_rtrees.cpp).
target_link_libraries(weft_harness PUBLIC ${WEFT_OPENCV_ML})
# `weft thin` reads and writes PNGs (thin_command.cpp).
target_link_libraries(weft PRIVATE weft_io)
target_link_libraries(weft_harness PRIVATE OpenMP::OpenMP_CXX)  # trials run one renderer thread per episode
