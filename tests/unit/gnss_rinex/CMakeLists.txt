ommgps_test(test_gnss_rinex
  SOURCES test_observation_reader.cpp test_hatanaka.cpp test_navigation_reader.cpp
          test_signal_selection.cpp test_malformed_files.cpp test_rtklib_convbin_crosscheck.cpp
  LIBS ommgps::gnss)

# Throughput and memory of streaming the 24 h ESBC file: prints figures, asserts nothing.
add_executable(bench_rinex_observation_read bench_rinex_observation_read.cpp)
target_link_libraries(bench_rinex_observation_read PRIVATE ommgps::gnss ommgps_warnings)
target_compile_definitions(bench_rinex_observation_read PRIVATE
  OMMGPS_SHARED_DATA="${OMMGPS_SHARED_DATA}")
