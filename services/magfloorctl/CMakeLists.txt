magfloor_service(magfloorctl SOURCES main.cpp DEPS magfloor_service magfloor_translate CLI11::CLI11)
