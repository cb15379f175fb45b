# libFuzzer targets (ASVSIM_FUZZ=ON, clang): one program per input boundary.
# tools/fuzz.sh builds them, seeds their corpora from the repository's own
# files and runs each for a bounded time; docs/reliability.md has the figures.
foreach(name protocol_decoder scenario_loader geojson_map png_map can_layout servo_packet)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE asvsim::core asvsim::io)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# the two pure codecs without dependencies are built from their own source
# (seconds instead of the whole libraries)
set(ASVSIM_FUZZ_STANDALONE
    laser_codec "${PROJECT_SOURCE_DIR}/src/io/protocol/laser_codec.cpp"
    nmea_codec "${PROJECT_SOURCE_DIR}/src/io/nmea/nmea.cpp")
while(ASVSIM_FUZZ_STANDALONE)
  list(POP_FRONT ASVSIM_FUZZ_STANDALONE name source)
  add_executable(fuzz_${name} ${name}_fuzz.cpp "${source}")
  target_include_directories(fuzz_${name} PRIVATE "${PROJECT_SOURCE_DIR}/include")
  target_link_libraries(fuzz_${name} PRIVATE Eigen3::Eigen)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endwhile()
# the NMEA codec writes its numbers with the one formatter
target_sources(fuzz_nmea_codec PRIVATE "${PROJECT_SOURCE_DIR}/src/core/core/format.cpp")
