find_package(benchmark REQUIRED)

# Google Benchmark programs.
add_executable(energy_benchmark energy_benchmark.cc)
target_link_libraries(energy_benchmark PRIVATE willmore_core benchmark::benchmark)
target_compile_options(energy_benchmark PRIVATE ${WILLMORE_WARNINGS})

# Timing tables and helpers, with gflags for their options.
foreach(name solver_benchmark restoration_benchmark evolver_benchmark
        scaling_benchmark fill_accuracy make_shapes)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE willmore_core gflags)
  target_compile_options(${name} PRIVATE ${WILLMORE_WARNINGS})
endforeach()
