add_subdirectory(config)
add_subdirectory(translate)
add_subdirectory(dds)
