# libFuzzer targets, one per reader (fuzz/reader_targets.hpp) and one for the option parsers: clang only
# (-DCMAKE_CXX_COMPILER=clang++ -DHSIG_BUILD_FUZZERS=ON; scripts/fuzz.sh does it).  The libraries are built with
# coverage instrumentation (-fsanitize=fuzzer-no-link) and ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HSIG_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
foreach(t chain_json obj ply bcc certificate pgm png ros_yaml movingai scen grid_json time_json graphml graphviz mesh_soup options)
  add_executable(fuzz_${t} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE HSIG_FUZZ_TARGET="${t}")
  target_link_libraries(fuzz_${t} PRIVATE hsig::tasks hsig_build_flags)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
