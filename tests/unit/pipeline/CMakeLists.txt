ommgps_test(test_pipeline_spp_run SOURCES test_spp_run.cpp LIBS ommgps::pipeline)
ommgps_test(test_pipeline_trip_runner SOURCES test_trip_runner.cpp LIBS ommgps::pipeline ommgps::simulation)
ommgps_test(test_pipeline_trip_list SOURCES test_trip_list.cpp LIBS ommgps::pipeline)
ommgps_test(test_pipeline_trip_epoch_source SOURCES test_trip_epoch_source.cpp LIBS ommgps::pipeline)
