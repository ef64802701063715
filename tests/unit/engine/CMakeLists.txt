ommgps_test(test_engine SOURCES test_engine_fix_mode.cpp LIBS ommgps::engine)
