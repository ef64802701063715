add_subdirectory(ommgps)
