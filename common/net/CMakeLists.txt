magfloor_library(magfloor_net SOURCES udp_socket.cpp port_reservation.cpp DEPS)
magfloor_gtest(net_test SOURCES tests/port_reservation_test.cpp DEPS magfloor_net)
