magfloor_service(magfloor-qos-table SOURCES main.cpp DEPS magfloor_introspection magfloor_config CLI11::CLI11)
