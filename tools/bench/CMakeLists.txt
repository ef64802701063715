# ommgps-spp-compare: runs `ommgps spp` and RTKLIB's rnx2rtkp side by side on the shared
# data sets and prints accuracy, epochs solved, throughput and peak memory of both.
#
# ommgps-spp is the `spp` subcommand built from the very same sources as `ommgps spp`, linked
# with only the modules it uses, so that the comparison does not wait for the other commands.
add_executable(ommgps_spp_only ../ommgps/main.cpp ../ommgps/commands.cpp ../ommgps/cli_args.cpp
               ../ommgps/cmd_spp.cpp ../ommgps/heap_pages.cpp ../ommgps/progress.cpp
               ../ommgps/trip_options.cpp)
set_target_properties(ommgps_spp_only PROPERTIES OUTPUT_NAME ommgps-spp)
target_link_libraries(ommgps_spp_only PRIVATE ommgps::gnss ommgps::geo ommgps::pipeline ommgps_warnings)
target_compile_definitions(ommgps_spp_only PRIVATE OMMGPS_VERSION="${PROJECT_VERSION}")

# Child processes measured by rusage, and rnx2rtkp run with the models set explicitly.
add_library(ommgps_bench_support STATIC bench_options.cpp child_process.cpp rnx2rtkp.cpp)
target_link_libraries(ommgps_bench_support PRIVATE ommgps_warnings)

add_executable(ommgps_spp_compare spp_compare.cpp)
set_target_properties(ommgps_spp_compare PROPERTIES OUTPUT_NAME ommgps-spp-compare)
target_link_libraries(ommgps_spp_compare PRIVATE ommgps_bench_support ommgps::gnss ommgps::geo GDAL::GDAL
                      ommgps_warnings)
target_compile_definitions(ommgps_spp_compare PRIVATE
  OMMGPS_SHARED_DATA="${OMMGPS_SHARED_DATA}"
  OMMGPS_SPP_BINARY="$<TARGET_FILE:ommgps_spp_only>")

# ommgps-bench: epochs per second and peak memory of parsing, SPP and the whole match
# pipeline against rnx2rtkp, for simulated trips of 1 to 24 h and the real ESBC 24 h file.
add_executable(ommgps_bench bench.cpp trip_cut.cpp)
set_target_properties(ommgps_bench PROPERTIES OUTPUT_NAME ommgps-bench)
target_link_libraries(ommgps_bench PRIVATE ommgps_bench_support ommgps::gnss ommgps::simulation
                      ommgps_warnings)
target_compile_definitions(ommgps_bench PRIVATE
  OMMGPS_SHARED_DATA="${OMMGPS_SHARED_DATA}"
  OMMGPS_CLI_BINARY="$<TARGET_FILE:ommgps_cli>")
add_dependencies(ommgps_bench ommgps_cli)
