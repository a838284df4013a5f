protobuf_generate_cpp(CONFIG_PROTO_SRCS CONFIG_PROTO_HDRS magfloor_config.proto topic_table.proto)
# Generated into the build tree at common/config/ so that "common/config/magfloor_config.pb.h" resolves.
add_library(magfloor_config_proto STATIC ${CONFIG_PROTO_SRCS})
target_link_libraries(magfloor_config_proto PUBLIC protobuf::libprotobuf)
target_include_directories(magfloor_config_proto SYSTEM PUBLIC ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})

magfloor_library(magfloor_quantity SOURCES quantity.cpp DEPS fmt::fmt)

magfloor_library(magfloor_config
  SOURCES loader.cpp validate.cpp field_path.cpp parameters.cpp
  DEPS magfloor_config_proto magfloor_quantity fmt::fmt)
target_compile_definitions(magfloor_config PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")

magfloor_gtest(config_test SOURCES tests/config_test.cpp DEPS magfloor_config)
