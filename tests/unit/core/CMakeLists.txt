ommgps_test(test_core SOURCES test_gps_time.cpp test_geodesy.cpp LIBS ommgps::core)
