magfloor_service(magfloor-supervisor SOURCES main.cpp DEPS magfloor_service magfloor_translate)
