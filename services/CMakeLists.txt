add_subdirectory(supervisor)
add_subdirectory(launcher)
add_subdirectory(magfloorctl)
add_subdirectory(planner)
