ommgps_test(test_gnss_spp
  SOURCES rtklib_abi.cpp test_rtklib_crosscheck.cpp test_models.cpp test_spp_solver.cpp
          test_navigation_store.cpp test_spp_real_data.cpp test_spp_velocity.cpp
          test_orbit_cache.cpp
  LIBS ommgps::gnss ${CMAKE_DL_LIBS})
# librtklib's callbacks (showmsg, settspan, settime) are defined in the test executable.
set_target_properties(test_gnss_spp PROPERTIES ENABLE_EXPORTS ON)
