# harness/: cross-checks, benchmark suites and their reports (weft_harness), and the `weft` CLI.
add_library(weft_harness
  check/check.cpp
  check/integral_check.cpp
  check/random_cases.cpp
  bench/bench.cpp
  bench/bench_results.cpp
  bench/integral_bench.cpp)
add_library(weft::harness ALIAS weft_harness)
target_include_directories(weft_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(weft_harness
  PUBLIC weft_engine
  PRIVATE benchmark::benchmark nlohmann_json::nlohmann_json ${OpenCV_LIBS})
weft_set_warnings(weft_harness)

add_executable(weft
  cli/main.cpp
  cli/backends_command.cpp
  cli/bench_command.cpp
  cli/check_command.cpp)
target_link_libraries(weft PRIVATE weft_harness CLI11::CLI11 nlohmann_json::nlohmann_json)
weft_set_warnings(weft)

add_executable(weft_benchmarks bench/benchmarks_main.cpp)
target_link_libraries(weft_benchmarks PRIVATE weft_harness benchmark::benchmark)
weft_set_warnings(weft_benchmarks)
