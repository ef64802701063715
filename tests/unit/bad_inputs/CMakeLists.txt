# The bad-input catalogue: each file of tests/data/bad_inputs with the exact error or
# warning the user sees, and the regression tests of the crashes the fuzz targets found.
ommgps_test(test_bad_inputs
  SOURCES test_bad_rinex.cpp test_bad_trip_files.cpp test_bad_route_and_dtm.cpp
          test_bad_engine_input.cpp test_bad_input_fit.cpp
  LIBS ommgps::pipeline)
