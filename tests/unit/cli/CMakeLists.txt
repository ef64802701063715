# The command-line front end, run as a program (its peer: the same engine one trip at a time).
ommgps_test(test_cli_batch SOURCES test_batch.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_batch ommgps_cli)
target_compile_definitions(test_cli_batch PRIVATE OMMGPS_CLI="$<TARGET_FILE:ommgps_cli>")
ommgps_test(test_cli_heap_pages
  SOURCES test_heap_pages.cpp ${PROJECT_SOURCE_DIR}/tools/ommgps/heap_pages.cpp)
ommgps_test(test_bench_options
  SOURCES test_bench_options.cpp ${PROJECT_SOURCE_DIR}/tools/bench/bench_options.cpp)
