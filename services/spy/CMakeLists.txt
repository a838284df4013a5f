find_library(READLINE_LIBRARY readline REQUIRED)
magfloor_service(magfloor-spy SOURCES main.cpp DEPS magfloor_introspection magfloor_service CLI11::CLI11 ${READLINE_LIBRARY})
target_compile_definitions(magfloor-spy PRIVATE MAGFLOOR_VERSION="${PROJECT_VERSION}")

# The spy built with AddressSanitizer for the churn test (tests/dds/spy_churn_test.cpp): its own code and the
# introspection library, where discovery callbacks meet samples and participants that come and go, are
# instrumented; Fast DDS and the project's other libraries link as they are built.
get_target_property(introspection_sources magfloor_introspection SOURCES)
get_target_property(introspection_dir magfloor_introspection SOURCE_DIR)
list(TRANSFORM introspection_sources PREPEND ${introspection_dir}/)
add_executable(magfloor-spy-asan main.cpp ${introspection_sources})
target_include_directories(magfloor-spy-asan PRIVATE ${MAGFLOOR_SOURCE_ROOT})
target_link_libraries(magfloor-spy-asan PRIVATE magfloor_dds magfloor_diagnostics magfloor_config
  nlohmann_json::nlohmann_json magfloor_service CLI11::CLI11 ${READLINE_LIBRARY} magfloor_warnings)
target_compile_definitions(magfloor-spy-asan PRIVATE MAGFLOOR_VERSION="${PROJECT_VERSION}")
target_compile_options(magfloor-spy-asan PRIVATE -fsanitize=address -fno-omit-frame-pointer -g1)
target_link_options(magfloor-spy-asan PRIVATE -fsanitize=address)
