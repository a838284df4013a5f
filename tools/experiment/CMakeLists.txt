magfloor_service(magfloor-experiment SOURCES main.cpp DEPS magfloor_experiment magfloor_config CLI11::CLI11)
