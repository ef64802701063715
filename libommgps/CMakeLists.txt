# The engine, one static library per module. The DEPENDS lists are the layering rule:
# a module may use only what it lists (and what those list); see ommgps_module below for how
# a header of a layer above fails to compile.
#
#   core                       time scales, geodesy, error types
#   gnss   geo                 bottom layer: satellites and receivers / frames, terrain, route
#   matching odometer          map matching criteria, CDOP / odometer calibration
#   engine  evaluation         the OMMGPS epoch loop / beacon and truth statistics
#   io                         file formats
#   pipeline simulation        the trip runner, its setup, batch and the SPP file loop /
#                              the trip simulator
# Each module compiles against an include folder of its own in the build tree, holding links
# to its own headers and to those of the modules below it, and nothing else: an include that
# reaches up fails to compile, not only to link.
function(ommgps_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  set(visible ${name})
  foreach(dep ${M_DEPENDS})
    if(dep MATCHES "^ommgps::(.+)$")
      get_property(below GLOBAL PROPERTY OMMGPS_VISIBLE_${CMAKE_MATCH_1})
      list(APPEND visible ${below})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY OMMGPS_VISIBLE_${name} ${visible})
  set(include_root ${CMAKE_CURRENT_BINARY_DIR}/include/${name})
  file(REMOVE_RECURSE ${include_root})
  file(MAKE_DIRECTORY ${include_root}/ommgps)
  foreach(module ${visible})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/ommgps/${module}
         ${include_root}/ommgps/${module} SYMBOLIC)
  endforeach()

  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(ommgps_${name} STATIC ${sources})
    target_include_directories(ommgps_${name} PUBLIC ${include_root})
    target_link_libraries(ommgps_${name} PUBLIC ${M_DEPENDS}
                          PRIVATE ommgps_warnings ${M_PRIVATE_DEPENDS})
  else()  # a module whose sources have not landed yet: headers only
    add_library(ommgps_${name} INTERFACE)
    target_include_directories(ommgps_${name} INTERFACE ${include_root})
    target_link_libraries(ommgps_${name} INTERFACE ${M_DEPENDS})
  endif()
  add_library(ommgps::${name} ALIAS ommgps_${name})
endfunction()

ommgps_module(core DEPENDS Eigen3::Eigen)
ommgps_module(gnss DEPENDS ommgps::core PRIVATE_DEPENDS ZLIB::ZLIB)
ommgps_module(geo DEPENDS ommgps::core PRIVATE_DEPENDS PROJ::proj GDAL::GDAL GEOS::geos_c)
ommgps_module(matching DEPENDS ommgps::geo ommgps::gnss)
ommgps_module(odometer DEPENDS ommgps::geo)
ommgps_module(engine DEPENDS ommgps::matching ommgps::odometer)
ommgps_module(evaluation DEPENDS ommgps::geo)
ommgps_module(io DEPENDS ommgps::engine ommgps::evaluation
              PRIVATE_DEPENDS GDAL::GDAL SQLite::SQLite3 ZLIB::ZLIB nlohmann_json::nlohmann_json)
ommgps_module(pipeline DEPENDS ommgps::io PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
ommgps_module(simulation DEPENDS ommgps::io PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

add_library(ommgps INTERFACE)
add_library(ommgps::ommgps ALIAS ommgps)
target_link_libraries(ommgps INTERFACE ommgps::pipeline ommgps::simulation)
