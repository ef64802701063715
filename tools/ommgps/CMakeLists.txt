# The command-line front end: one file per subcommand, all running the same libommgps.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ommgps_cli ${cli_sources})
set_target_properties(ommgps_cli PROPERTIES OUTPUT_NAME ommgps)
target_link_libraries(ommgps_cli PRIVATE ommgps::ommgps ommgps_warnings)
target_compile_definitions(ommgps_cli PRIVATE OMMGPS_VERSION="${PROJECT_VERSION}"
  OMMGPS_SOURCE_DATA="${PROJECT_SOURCE_DIR}/data"
  OMMGPS_INSTALLED_DATA="${CMAKE_INSTALL_PREFIX}/share/ommgps")
install(TARGETS ommgps_cli RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/ommgps)
