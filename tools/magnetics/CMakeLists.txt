magfloor_service(magfloor-magnetics SOURCES main.cpp DEPS magfloor_magnetics magfloor_config CLI11::CLI11 fmt::fmt)
