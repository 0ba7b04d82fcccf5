# libFuzzer targets, with ASan and UBSan.  Configure with clang:
#   CXX=clang++ cmake -S . -B build-fuzz -DWILLMORE_FUZZ=ON \
#     -DWILLMORE_BUILD_TESTS=OFF -DWILLMORE_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz
#   build-fuzz/tests/fuzz/mesh_loader_fuzzer tests/fuzz/corpus/mesh_loader
# tools/fuzz.sh runs all three for a given time.
foreach(name mesh_loader energy flags)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE willmore_cli)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
