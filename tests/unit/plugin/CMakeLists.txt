# The QGIS plugin's tests: only where the plugin is built (QGIS development files found).
if(NOT TARGET ommgpsplugin)
  message(STATUS "QGIS plugin not built: its tests are skipped")
  return()
endif()

# ommgps_plugin_test(<name> SOURCES ... LIBS ...): a test with a headless QGIS.
function(ommgps_plugin_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  ommgps_test(${name} SOURCES qgis_environment.cpp ${T_SOURCES} LIBS ${T_LIBS})
  target_compile_definitions(${name} PRIVATE OMMGPS_PROJECT_VERSION="${PROJECT_VERSION}")
endfunction()

ommgps_plugin_test(test_plugin_module SOURCES test_plugin_module.cpp LIBS ommgps_qgis)
target_compile_definitions(test_plugin_module PRIVATE
                           OMMGPS_PLUGIN_MODULE="$<TARGET_FILE:ommgpsplugin>")
add_dependencies(test_plugin_module ommgpsplugin)
