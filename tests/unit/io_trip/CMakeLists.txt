ommgps_test(test_io_trip SOURCES test_csv_readers.cpp test_nmea_reader.cpp LIBS ommgps::io)
