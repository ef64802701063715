# libFuzzer targets, one per reader and one for the engine (tools/fuzz.sh runs them).
# Built only with -DOMMGPS_FUZZ=ON and clang; the library is instrumented for coverage here
# so that a normal build is not.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OMMGPS_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

foreach(module core gnss geo matching odometer engine evaluation io simulation)
  get_target_property(type ommgps_${module} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(ommgps_${module} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

# ommgps_fuzz_target(<name> <libs...>): tests/fuzz/<name>.cpp as a libFuzzer executable.
function(ommgps_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN} ommgps_warnings)
endfunction()

ommgps_fuzz_target(fuzz_rinex_observation ommgps::gnss)
ommgps_fuzz_target(fuzz_rinex_navigation ommgps::gnss)
ommgps_fuzz_target(fuzz_nmea ommgps::io)
ommgps_fuzz_target(fuzz_trip_csv ommgps::pipeline)
ommgps_fuzz_target(fuzz_engine ommgps::engine)
ommgps_fuzz_target(fuzz_trip_pipeline ommgps::pipeline)
add_custom_target(ommgps_fuzz_targets DEPENDS fuzz_rinex_observation fuzz_rinex_navigation
                  fuzz_nmea fuzz_trip_csv fuzz_engine fuzz_trip_pipeline)
