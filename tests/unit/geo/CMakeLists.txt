ommgps_test(test_geo
  SOURCES test_frames.cpp test_terrain.cpp test_polyline.cpp test_route.cpp
  LIBS ommgps::geo GDAL::GDAL)
