magfloor_service(magfloorctl SOURCES main.cpp DEPS magfloor_service magfloor_translate magfloor_planner magfloor_status CLI11::CLI11)
