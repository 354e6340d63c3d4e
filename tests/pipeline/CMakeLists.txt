# Pipeline tests: commands and stages end to end.
weft_add_test(cli_test LABEL pipeline SOURCES cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE WEFT_CLI="$<TARGET_FILE:weft>")
add_dependencies(cli_test weft)
