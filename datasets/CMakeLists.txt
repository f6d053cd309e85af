add_subdirectory(scene)
add_subdirectory(poly)
add_subdirectory(argoverse2)
add_subdirectory(waymo)
