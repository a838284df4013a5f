find_library(READLINE_LIBRARY readline REQUIRED)
magfloor_service(magfloor-spy SOURCES main.cpp DEPS magfloor_introspection magfloor_service CLI11::CLI11 ${READLINE_LIBRARY})
target_compile_definitions(magfloor-spy PRIVATE MAGFLOOR_VERSION="${PROJECT_VERSION}")
