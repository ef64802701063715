ommgps_test(test_io_spp_run SOURCES test_spp_run.cpp LIBS ommgps::io)
ommgps_test(test_io_trip_runner SOURCES test_trip_runner.cpp LIBS ommgps::io ommgps::simulation)
ommgps_test(test_io_beacon_locator SOURCES test_beacon_locator.cpp LIBS ommgps::io)
ommgps_test(test_io_trip_list SOURCES test_trip_list.cpp LIBS ommgps::io)
