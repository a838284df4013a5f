add_subdirectory(support)
add_subdirectory(dds)
add_subdirectory(system)
add_subdirectory(realtime)
