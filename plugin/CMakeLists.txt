# The QGIS plugin: a thin adapter from QGIS layers to libommgps and back (no algorithm lives
# here). Three parts:
#   processing/  the "ommgps" Processing provider, its algorithms and the layer adapters
#                (static library, linked by the plugin module and by the plugin tests)
#   desktop/     the C++ plugin module QGIS loads (libommgpsplugin.so): entry points, and
#                the OMMGPS panel from ui/panel/
# Its Python side (the classFactory qgis_process loads, the ctypes shim) is the package
# `ommgps` of python/ (one package for QGIS and the Python API); this adds its metadata.txt
# and icon.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Xml Svg)
include(${PROJECT_SOURCE_DIR}/metadata/plugin_metadata.cmake)

ommgps_plugin_metadata(${OMMGPS_PACKAGE_DIR}/metadata.txt)

# QGIS ships no CMake targets; this one carries its headers (as system headers, so our
# warning flags do not fire on them) and libraries.
add_library(ommgps_qgis INTERFACE)
target_include_directories(ommgps_qgis SYSTEM INTERFACE ${QGIS_INCLUDE_DIR})
target_link_libraries(ommgps_qgis INTERFACE ${QGIS_CORE_LIBRARY} ${QGIS_GUI_LIBRARY}
                      ${QGIS_ANALYSIS_LIBRARY} Qt5::Core Qt5::Gui Qt5::Widgets Qt5::Xml Qt5::Svg)

file(GLOB processing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/processing/*.cpp)
add_library(ommgps_qgis_processing STATIC ${processing_sources} ${PROJECT_SOURCE_DIR}/ui/ommgps.qrc)
set_target_properties(ommgps_qgis_processing PROPERTIES AUTOMOC ON AUTORCC ON)
configure_file(plugin_metadata.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plugin_metadata.hpp
               @ONLY)
target_include_directories(ommgps_qgis_processing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ommgps_qgis_processing PUBLIC ommgps::ommgps ommgps_qgis
                      PRIVATE ommgps_warnings)

# The OMMGPS panel (ui/panel/): the dock, its plots and tables and the trip run, linked by
# the plugin module and by the panel's test.
file(GLOB panel_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/panel/*.cpp)
add_library(ommgps_qgis_panel STATIC ${panel_sources})
set_target_properties(ommgps_qgis_panel PROPERTIES AUTOMOC ON)
target_include_directories(ommgps_qgis_panel PUBLIC ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(ommgps_qgis_panel PUBLIC ommgps::ommgps ommgps_qgis
                      PRIVATE ommgps_warnings)

file(GLOB desktop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/*.cpp)
add_library(ommgpsplugin MODULE ${desktop_sources})
set_target_properties(ommgpsplugin PROPERTIES AUTOMOC ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
# Export only the plugin entry points, not the static libraries' symbols, so nothing of
# libommgps can clash with a symbol of QGIS or of another plugin.
target_link_options(ommgpsplugin PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
target_link_libraries(ommgpsplugin PRIVATE ommgps_qgis_panel ommgps_qgis_processing
                      ommgps_warnings)

configure_file(${PROJECT_SOURCE_DIR}/ui/icons/ommgps.svg ${OMMGPS_PACKAGE_DIR}/icons/ommgps.svg
               COPYONLY)

# Component qgis_plugin: `cmake --install <build> --component qgis_plugin --prefix <dir>`
# (python/CMakeLists.txt installs the package folder with it).
install(TARGETS ommgpsplugin LIBRARY DESTINATION lib/qgis/plugins COMPONENT qgis_plugin)
