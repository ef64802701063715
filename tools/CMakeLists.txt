add_subdirectory(ommgps)
add_subdirectory(bench)
