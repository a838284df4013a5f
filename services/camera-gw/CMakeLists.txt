magfloor_service(magfloor-camera-gw SOURCES main.cpp DEPS magfloor_service magfloor_translate magfloor_net)
