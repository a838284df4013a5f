# Common compile settings and helpers for MagFloor's own targets.
add_library(magfloor_warnings INTERFACE)
target_compile_options(magfloor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# magfloor_library(<name> SOURCES ... DEPS ...): a common/ core library.
function(magfloor_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${MAGFLOOR_SOURCE_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE magfloor_warnings)
endfunction()

# magfloor_service(<binary> SOURCES ... DEPS ...): a thin service process in bin/.
function(magfloor_service name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} magfloor_warnings)
endfunction()

# magfloor_gtest(<name> SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s]): a GoogleTest binary registered with ctest.
function(magfloor_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main magfloor_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}"
    MAGFLOOR_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    MAGFLOOR_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/tests")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

# magfloor_benchmark(<name> SOURCES ... DEPS ...): a Google Benchmark binary run by ./magfloor bench.
function(magfloor_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main magfloor_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MAGFLOOR_BENCH_DIR})
endfunction()
