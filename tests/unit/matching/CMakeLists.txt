ommgps_test(test_matching SOURCES test_cdop.cpp test_criteria.cpp LIBS ommgps::matching)
