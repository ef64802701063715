# The QGIS plugin's tests: only where the plugin is built (QGIS development files found).
if(NOT TARGET ommgpsplugin)
  message(STATUS "QGIS plugin not built: its tests are skipped")
  return()
endif()

# ommgps_plugin_test(<name> SOURCES ... LIBS ...): a test with a headless QGIS. Starting
# QGIS costs about a second, so each executable is one ctest test (QGIS starts once for
# all its cases) instead of one per case: the per-case tests gtest_discover_tests would add
# are dropped from this folder (TEST_INCLUDE_FILES is where it records them).
function(ommgps_plugin_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  ommgps_test(${name} SOURCES qgis_environment.cpp ${T_SOURCES} LIBS ${T_LIBS})
  set_property(DIRECTORY PROPERTY TEST_INCLUDE_FILES "")
  target_compile_definitions(${name} PRIVATE OMMGPS_PROJECT_VERSION="${PROJECT_VERSION}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

ommgps_plugin_test(test_plugin_module SOURCES test_plugin_module.cpp LIBS ommgps_qgis)
target_compile_definitions(test_plugin_module PRIVATE
                           OMMGPS_PLUGIN_MODULE="$<TARGET_FILE:ommgpsplugin>")
add_dependencies(test_plugin_module ommgpsplugin)

ommgps_plugin_test(test_plugin_processing
  SOURCES processing_harness.cpp test_build_offset_route.cpp test_match_trip.cpp
          test_model.cpp test_output_style.cpp test_route_from_gtfs.cpp test_simulate_trip.cpp
  LIBS ommgps_qgis_processing GDAL::GDAL)
# The command line, whose tables the plugin's must equal (the satellites table).
target_compile_definitions(test_plugin_processing PRIVATE OMMGPS_CLI="$<TARGET_FILE:ommgps_cli>")
add_dependencies(test_plugin_processing ommgps_cli)

ommgps_plugin_test(test_panel SOURCES test_panel.cpp
  LIBS ommgps_qgis_panel ommgps_qgis_processing)

# Real QGIS (Xvfb) and qgis_process: tests/desktop, built only with the plugin.
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/desktop ${PROJECT_BINARY_DIR}/tests/desktop)
