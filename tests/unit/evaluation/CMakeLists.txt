ommgps_test(test_evaluation
  SOURCES test_error_statistics.cpp test_beacon_evaluation.cpp test_trajectory_errors.cpp
    test_quantile_sketch.cpp
  LIBS ommgps::evaluation)
