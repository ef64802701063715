ommgps_test(test_io_route
  SOURCES test_route_source.cpp test_gtfs_shapes.cpp test_outputs.cpp test_sample_data.cpp
          test_geopackage_rtree.cpp test_geopackage_rows.cpp
  LIBS ommgps::io GDAL::GDAL SQLite::SQLite3)
