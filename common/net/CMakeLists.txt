magfloor_library(magfloor_net SOURCES udp_socket.cpp DEPS)
