ommgps_test(test_io_spp_run SOURCES test_spp_run.cpp LIBS ommgps::io)
