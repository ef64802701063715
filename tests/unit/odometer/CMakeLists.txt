ommgps_test(test_odometer
  SOURCES test_calibration_window.cpp test_odometer_calibration.cpp test_odometer_counter.cpp
          test_odometer_resampler.cpp test_smartloc_calibration.cpp
  LIBS ommgps::odometer)
