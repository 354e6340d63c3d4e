# Pipeline tests: commands and stages end to end.
weft_add_test(cli_test LABEL pipeline SOURCES cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(cli_test weft)
weft_add_test(thin_cli_test LABEL pipeline SOURCES thin_cli_test.cpp LIBRARIES weft_kernels weft_io)
target_compile_definitions(thin_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(thin_cli_test weft)
weft_add_test(finddd_cli_test LABEL pipeline SOURCES finddd_cli_test.cpp LIBRARIES weft_kernels weft_io)
target_compile_definitions(finddd_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(finddd_cli_test weft)
weft_add_test(harness_cli_test LABEL pipeline SOURCES harness_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(harness_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(harness_cli_test weft weft_benchmarks)
weft_add_test(instructions_cli_test LABEL slow SOURCES instructions_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(instructions_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(instructions_cli_test weft weft_benchmarks)
# The Table 2 generator on the committed benchmark JSON: every descriptor of the paper's table gets a row.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME finddd_table2_script
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/finddd_table2.py
            ${PROJECT_SOURCE_DIR}/bench_results/finddd_table2.json)
  set_tests_properties(finddd_table2_script PROPERTIES LABELS pipeline
    PASS_REGULAR_EXPRESSION "FINDDD \\(o = 13\\).*FINDDD \\(o = 41\\).*FPFH.*SHOT.*extrapolated"
    FAIL_REGULAR_EXPRESSION "Not in this run|Traceback")
endif()
weft_add_test(pickup_cli_test LABEL pipeline SOURCES pickup_cli_test.cpp LIBRARIES weft_io)
target_compile_definitions(pickup_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(pickup_cli_test weft)
weft_add_test(boundary_component_test LABEL pipeline SOURCES boundary_component_test.cpp
  LIBRARIES weft_engine weft_hw_emul ${OpenCV_LIBS})
weft_add_test(boundary_cli_test LABEL pipeline SOURCES boundary_cli_test.cpp LIBRARIES weft_io)
target_compile_definitions(boundary_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(boundary_cli_test weft)
weft_add_test(register_cli_test LABEL pipeline SOURCES register_cli_test.cpp
  LIBRARIES weft_engine weft_harness weft_io nlohmann_json::nlohmann_json)
target_compile_definitions(register_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(register_cli_test weft)
weft_add_test(regrasp_cli_test LABEL pipeline SOURCES regrasp_cli_test.cpp
  LIBRARIES weft_engine weft_hw_emul weft_io nlohmann_json::nlohmann_json)
target_compile_definitions(regrasp_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(regrasp_cli_test weft)
# The robot loop's forests trained on 3 garments a class (≈ 1–2 min on 2 cores, once: cached in build/*/cache),
# so the CLI tests of the loop need not train the full ones `make run` builds (harness/CMakeLists.txt).
add_test(NAME small_loop_forest COMMAND weft arf cache --train-instances 3 --dir ${CMAKE_BINARY_DIR}/cache)
set_tests_properties(small_loop_forest PROPERTIES LABELS pipeline FIXTURES_SETUP small_loop_forest)
# weft robot end to end: the simulated robot loop on a one-garment pile (two runs, ≈ 15 s each on 2 idle cores).
weft_add_test(robot_cli_test LABEL pipeline FIXTURE small_loop_forest COST 150 SOURCES robot_cli_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(robot_cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(robot_cli_test weft)
# ARF on hw_emul's rendered hanging garments: data, determinism, training and scoring (issue 8 part 4).
weft_add_test(arf_hw_emul_test LABEL pipeline SOURCES arf_hw_emul_test.cpp LIBRARIES weft_harness)
# The folding stage on hw_emul: a towel laid flat, folded and checked by perception (≈ 10 s on an idle core).
weft_add_test(garment_folding_test LABEL pipeline SOURCES garment_folding_test.cpp LIBRARIES weft_engine weft_hw_emul)
weft_add_test(laid_deformation_test LABEL pipeline SOURCES laid_deformation_test.cpp LIBRARIES weft_engine weft_hw_emul weft_harness)
# Ridge points on cloth settled over rods and on pile-3, against crests taken from the settled meshes.
weft_add_test(ridge_rendered_test LABEL pipeline SOURCES ridge_rendered_test.cpp mesh_crests.cpp pile_ridge_probe.cpp
  LIBRARIES weft_engine weft_hw_emul)
weft_add_test(ridge_pile_seeds_test LABEL slow SOURCES ridge_pile_seeds_test.cpp mesh_crests.cpp pile_ridge_probe.cpp
  LIBRARIES weft_engine weft_hw_emul)
# weft trials on 2 episodes (issue 17 part 0): the contract and honest verdicts; the longest test of
# `make test` (each episode may unfold up to four times). The same 2 episodes run one at a time and two at
# once, for the tally's independence of the thread count, take twice as long: `make check`.
weft_add_test(trials_cli_test LABEL pipeline FIXTURE small_loop_forest COST 600 SOURCES trials_cli_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
weft_add_test(trials_threads_test LABEL slow FIXTURE small_loop_forest COST 600 SOURCES trials_threads_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
# 20 episodes with the loop's default forests (trained by the loop_forest fixture when missing, minutes):
# each stage at or above the floor under its measured rate (issue 17), about 6 minutes on 2 cores.
add_test(NAME loop_forest COMMAND weft arf cache --dir ${CMAKE_BINARY_DIR}/cache)
set_tests_properties(loop_forest PROPERTIES LABELS slow FIXTURES_SETUP loop_forest)
weft_add_test(trials_floor_test LABEL slow FIXTURE loop_forest COST 400 SOURCES trials_floor_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
# weft trials --task coat-check (seed 004 §V-B, issue 21): 2 episodes for the contract (seconds), and 50
# on a seed of their own against a floor under their measured rate (about a minute on 2 cores).
weft_add_test(coat_check_cli_test LABEL pipeline SOURCES coat_check_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
weft_add_test(coat_check_floor_test LABEL slow COST 120 SOURCES coat_check_floor_test.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
foreach(trials_test trials_cli_test trials_threads_test trials_floor_test coat_check_cli_test coat_check_floor_test)
  target_compile_definitions(${trials_test} PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
  add_dependencies(${trials_test} weft)
endforeach()
weft_add_test(cloth_folding_test LABEL pipeline SOURCES cloth_folding_test.cpp LIBRARIES weft_hw_emul)
