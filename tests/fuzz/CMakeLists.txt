# libFuzzer targets, with ASan and UBSan.  Configure with clang:
#   CXX=clang++ cmake -S . -B build-fuzz -DWILLMORE_FUZZ=ON \
#     -DWILLMORE_BUILD_TESTS=OFF -DWILLMORE_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz
#   build-fuzz/tests/fuzz/mesh_loader_fuzzer tests/fuzz/corpus/mesh_loader
# tools/fuzz.sh runs all three for a given time.
# The mesh loader and energy targets need willmore::energy alone, so that a
# tree that builds only that layer can fuzz them.
foreach(name mesh_loader energy flags)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  if(name STREQUAL "flags")
    target_link_libraries(${name}_fuzzer PRIVATE willmore_cli)
  else()
    target_link_libraries(${name}_fuzzer PRIVATE willmore_energy)
  endif()
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
