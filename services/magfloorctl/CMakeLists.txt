magfloor_service(magfloorctl SOURCES main.cpp DEPS magfloor_service magfloor_translate magfloor_planner CLI11::CLI11)
