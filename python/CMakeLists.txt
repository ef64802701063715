# The Python package `ommgps`, assembled at ${build}/python/ommgps exactly as it is installed:
#   - the API over libommgps (ommgps/*.py) and its compiled half, the extension _native
#     (native/, pybind11), built where pybind11 and Debian's Python 3 are found;
#   - fleet.py, the Dask fleet runner (python3 -m ommgps.fleet);
#   - the QGIS entry point classFactory and the ctypes shim that registers the native
#     Processing provider of libommgpsplugin.so (qgis_shim.py); plugin/CMakeLists.txt adds
#     metadata.txt and the icon where the plugin is built.
# One package serves QGIS (share/qgis/python/plugins/ommgps) and Python: it imports neither
# qgis nor pandas until asked.
set(OMMGPS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/ommgps CACHE INTERNAL
    "The ommgps Python package in the build tree")

file(GLOB package_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/ommgps
     ${CMAKE_CURRENT_SOURCE_DIR}/ommgps/*.py ${CMAKE_CURRENT_SOURCE_DIR}/ommgps/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/ommgps/py.typed)
foreach(f ${package_files})
  configure_file(ommgps/${f} ${OMMGPS_PACKAGE_DIR}/${f} COPYONLY)
endforeach()
# The shim finds libommgpsplugin.so relative to its installed folder.
file(RELATIVE_PATH OMMGPS_SHIM_TO_NATIVE
     ${CMAKE_INSTALL_PREFIX}/share/qgis/python/plugins/ommgps ${CMAKE_INSTALL_PREFIX}/lib/qgis/plugins)
configure_file(ommgps/qgis_shim.py.in ${OMMGPS_PACKAGE_DIR}/qgis_shim.py @ONLY)

# Debian's interpreter, not one a PATH entry (pyenv) puts first: the module is for python3.
find_program(OMMGPS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(OMMGPS_PYTHON3)
  set(Python3_EXECUTABLE ${OMMGPS_PYTHON3})
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(OMMGPS_BUILD_PYTHON "Build the Python module ommgps._native (pybind11)" ${python_default})

if(OMMGPS_BUILD_PYTHON)
  file(GLOB native_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/*.cpp)
  pybind11_add_module(ommgps_python ${native_sources})
  set_target_properties(ommgps_python PROPERTIES OUTPUT_NAME _native
                        LIBRARY_OUTPUT_DIRECTORY ${OMMGPS_PACKAGE_DIR})
  target_link_libraries(ommgps_python PRIVATE ommgps::ommgps ommgps_warnings)
else()
  message(STATUS "pybind11 or Python 3 development files not found: ommgps._native is not built")
endif()

# Component qgis_plugin: the package is the QGIS plugin folder too. Debian's python3 reaches
# it through a link from dist-packages (the .deb adds it). The extension is installed as a
# target, so that a stripping install (CPack's) strips it like the other binaries.
install(DIRECTORY ${OMMGPS_PACKAGE_DIR} DESTINATION share/qgis/python/plugins
        COMPONENT qgis_plugin PATTERN __pycache__ EXCLUDE PATTERN "_native*.so" EXCLUDE)
if(OMMGPS_BUILD_PYTHON)
  install(TARGETS ommgps_python LIBRARY DESTINATION share/qgis/python/plugins/ommgps
          COMPONENT qgis_plugin)
endif()
