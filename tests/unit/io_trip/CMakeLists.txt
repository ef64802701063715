ommgps_test(test_io_trip SOURCES test_csv_readers.cpp test_csv_table.cpp test_decimal_text.cpp
  test_fix_layer_reader.cpp test_match_output_csv.cpp
  test_nmea_reader.cpp
  LIBS ommgps::io)
