ommgps_test(test_engine SOURCES test_engine_fix_mode.cpp test_error_level.cpp test_odometer_bridging.cpp
  test_tight_parts.cpp
  LIBS ommgps::engine)
