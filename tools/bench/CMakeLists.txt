# ommgps-spp-compare: runs `ommgps spp` and RTKLIB's rnx2rtkp side by side on the shared
# data sets and prints accuracy, epochs solved, throughput and peak memory of both.
#
# ommgps-spp is the `spp` subcommand built from the very same sources as `ommgps spp`, linked
# with only the modules it uses, so that the comparison does not wait for the other commands.
add_executable(ommgps_spp_only ../ommgps/main.cpp ../ommgps/commands.cpp ../ommgps/cli_args.cpp
               ../ommgps/cmd_spp.cpp)
set_target_properties(ommgps_spp_only PROPERTIES OUTPUT_NAME ommgps-spp)
target_link_libraries(ommgps_spp_only PRIVATE ommgps::gnss ommgps::geo ommgps::io ommgps_warnings)
target_compile_definitions(ommgps_spp_only PRIVATE OMMGPS_VERSION="${PROJECT_VERSION}")

add_executable(ommgps_spp_compare spp_compare.cpp)
set_target_properties(ommgps_spp_compare PROPERTIES OUTPUT_NAME ommgps-spp-compare)
target_link_libraries(ommgps_spp_compare PRIVATE ommgps::gnss ommgps::geo GDAL::GDAL ommgps_warnings)
target_compile_definitions(ommgps_spp_compare PRIVATE
  OMMGPS_SHARED_DATA="${OMMGPS_SHARED_DATA}"
  OMMGPS_SPP_BINARY="$<TARGET_FILE:ommgps_spp_only>")
