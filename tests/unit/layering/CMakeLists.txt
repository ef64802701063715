# An include that reaches up a layer fails to compile (libommgps/CMakeLists.txt): each case
# is compiled against one module's own include folder and must stop at the upper header.
function(ommgps_layering_test module source upper)
  get_target_property(dirs ommgps_${module} INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM dirs PREPEND -I)
  add_test(NAME layering_${module}_cannot_include_${upper}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only ${dirs}
                   -I${EIGEN3_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set_tests_properties(layering_${module}_cannot_include_${upper} PROPERTIES
    PASS_REGULAR_EXPRESSION "ommgps/${upper}/[a-z_]+\\.hpp: No such file")
endfunction()
ommgps_layering_test(gnss gnss_reaches_up.cpp geo)
ommgps_layering_test(engine engine_reaches_up.cpp io)
