add_subdirectory(scene)
add_subdirectory(poly)
add_subdirectory(waymo)
