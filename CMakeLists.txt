cmake_minimum_required(VERSION 3.25)
project(ommgps VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Odometer and map-matched GPS positioning on a known route")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the core links into the QGIS plugin module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(OMMGPS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMMGPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMMGPS_WERROR "Treat warnings as errors" OFF)
option(OMMGPS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

# Where the read-only real data sets live (never shipped, see ../shared/data/README.md).
set(OMMGPS_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the real data sets used by tests and benchmarks")

add_library(ommgps_warnings INTERFACE)
target_compile_options(ommgps_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${OMMGPS_WERROR}>:-Werror>)
if(OMMGPS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PROJ REQUIRED CONFIG)
find_package(GDAL REQUIRED)
find_package(GEOS REQUIRED CONFIG)
find_package(ZLIB REQUIRED)
find_package(SQLite3 REQUIRED)  # the GeoPackage R-tree bulk load writes SQLite directly
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(libommgps)
add_subdirectory(tools)
# The Python package ommgps (API, fleet, QGIS entry point); before the plugin, which adds
# its metadata to it.
add_subdirectory(python)

# The QGIS plugin (plugin/, ui/, metadata/), built where QGIS's development files are found.
option(OMMGPS_BUILD_PLUGIN "Build the QGIS plugin and its Python shim" ON)
if(OMMGPS_BUILD_PLUGIN)
  list(APPEND CMAKE_MODULE_PATH /usr/share/qgis)
  find_package(QGIS)
  if(QGIS_FOUND)
    add_subdirectory(plugin)
  else()
    message(STATUS "QGIS development files not found: the QGIS plugin is not built")
  endif()
endif()

if(OMMGPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMMGPS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)  # last: CPack packages every install rule above
