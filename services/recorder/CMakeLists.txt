magfloor_service(magfloor-recorder SOURCES main.cpp DEPS magfloor_introspection magfloor_service CLI11::CLI11)
