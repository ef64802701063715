# The QGIS plugin outside GoogleTest: real QGIS under Xvfb, and qgis_process against an
# installed tree. Both skip (exit 77) where xvfb-run, qgis or qgis_process.bin is missing.
# Added from tests/unit/plugin/CMakeLists.txt, so only where the plugin is built.
# The drivers use only the standard library, but run them with the Python QGIS embeds
# (Debian's): QGIS inherits their environment, and another Python's (a pyenv one puts
# itself first on PATH) makes QGIS's Python look for its modules in the wrong place.
find_program(OMMGPS_QGIS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_test(NAME plugin_desktop_xvfb
         COMMAND ${OMMGPS_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_desktop_test.py
                 $<TARGET_FILE_DIR:ommgpsplugin> ${CMAKE_CURRENT_BINARY_DIR}/desktop
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin-desktop.png)
add_test(NAME plugin_qgis_process
         COMMAND ${OMMGPS_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_headless_test.py
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/headless)
add_test(NAME plugin_qgis_process_match
         COMMAND ${OMMGPS_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_headless_match_test.py
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:ommgps_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/headless-match)
add_test(NAME plugin_panel_xvfb
         COMMAND ${OMMGPS_QGIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_panel_test.py
                 $<TARGET_FILE_DIR:ommgpsplugin> ${CMAKE_CURRENT_BINARY_DIR}/panel
                 ${CMAKE_CURRENT_BINARY_DIR}/plugin-panel.png)
# Each starts a whole QGIS: run them alone rather than beside other tests on 2 cores.
set_tests_properties(plugin_desktop_xvfb plugin_panel_xvfb plugin_qgis_process
                     plugin_qgis_process_match PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS "qgis;desktop")
