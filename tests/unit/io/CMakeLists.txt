ommgps_test(test_io_beacon_locator SOURCES test_beacon_locator.cpp LIBS ommgps::io)
