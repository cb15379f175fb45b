# libFuzzer targets (ASVSIM_FUZZ=ON, clang): one program per input boundary.
# tools/fuzz.sh builds them, seeds their corpora from the repository's own
# files and runs each for a bounded time; docs/reliability.md has the figures.
foreach(name protocol_decoder scenario_loader geojson_map png_map can_layout servo_packet)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE asvsim::core asvsim::io)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
