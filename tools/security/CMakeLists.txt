magfloor_service(magfloor-security SOURCES main.cpp DEPS magfloor_security magfloor_config magfloor_launch CLI11::CLI11)
