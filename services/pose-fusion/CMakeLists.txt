magfloor_service(magfloor-pose-fusion SOURCES main.cpp DEPS magfloor_service magfloor_translate)
