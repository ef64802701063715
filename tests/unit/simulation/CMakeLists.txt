ommgps_test(test_simulation
  SOURCES test_urban_canyon.cpp test_trip_models.cpp test_simulated_rinex.cpp
          test_carrier_and_doppler.cpp
          test_trip_simulator.cpp
  LIBS ommgps::simulation)
