magfloor_service(magfloor-soak SOURCES main.cpp
  DEPS magfloor_launch magfloor_dds magfloor_diagnostics magfloor_service magfloor_config CLI11::CLI11 fmt::fmt)
add_dependencies(magfloor-soak magfloor-launch magfloorctl magfloor-spy magfloor-recorder)
