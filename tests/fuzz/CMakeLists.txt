# The decoders built a second time with clang, libFuzzer, ASan and UBSan (Debian's clang and libclang-rt-14-dev),
# and run for a bounded time in the suite. The corpus starts from a valid datagram of each kind (made by the
# seed generator) and grows in the build tree only.
find_program(MAGFLOOR_CLANGXX NAMES clang++-14 clang++)
if(NOT MAGFLOOR_CLANGXX)
  message(FATAL_ERROR "clang++ not found: run ./magfloor setup (it installs clang and libclang-rt-14-dev)")
endif()
set(fuzz_bin ${CMAKE_BINARY_DIR}/tests/sensor_datagram_fuzz)
add_custom_command(OUTPUT ${fuzz_bin}
  COMMAND ${MAGFLOOR_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -I${MAGFLOOR_SOURCE_ROOT} ${CMAKE_CURRENT_SOURCE_DIR}/sensor_datagram_fuzz.cpp
          ${MAGFLOOR_SOURCE_ROOT}/common/sensing/vicon_codec.cpp ${MAGFLOOR_SOURCE_ROOT}/common/sensing/laser_codec.cpp
          -o ${fuzz_bin}
  DEPENDS sensor_datagram_fuzz.cpp ${MAGFLOOR_SOURCE_ROOT}/common/sensing/vicon_codec.cpp
          ${MAGFLOOR_SOURCE_ROOT}/common/sensing/laser_codec.cpp
  COMMENT "libFuzzer target for the sensor datagrams")
add_custom_target(sensor_datagram_fuzz ALL DEPENDS ${fuzz_bin})

add_executable(fuzz_seed_corpus seed_corpus.cpp)
target_link_libraries(fuzz_seed_corpus PRIVATE magfloor_sensing)
set(corpus ${CMAKE_BINARY_DIR}/tests/fuzz_corpus)
add_test(NAME sensor_datagram_fuzz
  COMMAND sh -c "mkdir -p ${corpus} && $<TARGET_FILE:fuzz_seed_corpus> ${corpus} && ${fuzz_bin} -max_total_time=20 -seed=1 -print_final_stats=1 ${corpus}")
set_tests_properties(sensor_datagram_fuzz PROPERTIES TIMEOUT 120 LABELS fuzz)
