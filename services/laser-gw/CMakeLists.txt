magfloor_service(magfloor-laser-gw SOURCES main.cpp DEPS magfloor_service magfloor_translate magfloor_net)
