magfloor_service(magfloor-launch SOURCES main.cpp DEPS magfloor_launch magfloor_config CLI11::CLI11 fmt::fmt)
