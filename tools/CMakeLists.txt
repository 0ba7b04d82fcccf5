find_package(benchmark REQUIRED)

# Google Benchmark programs.
add_executable(energy_benchmark energy_benchmark.cc)
target_link_libraries(energy_benchmark PRIVATE willmore_core benchmark::benchmark)
target_compile_options(energy_benchmark PRIVATE ${WILLMORE_WARNINGS})

# Timing tables and helpers, with gflags for their options.
foreach(name solver_benchmark restoration_benchmark evolver_benchmark denoise_benchmark
        scaling_benchmark fill_accuracy make_shapes)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE willmore_core gflags)
  target_compile_options(${name} PRIVATE ${WILLMORE_WARNINGS})
endforeach()

# Smoke tests of the tools themselves, with checked outcomes: dogleg reaches
# the spot restoration's target (0.1% above the lowest W known, which the
# gradient methods and the semi-implicit scheme do not reach), and a missing
# output folder is a one-line error, not an abort.
if(WILLMORE_BUILD_TESTS)
  add_test(NAME solver_benchmark_spot_dogleg_reaches_target
    COMMAND solver_benchmark --case_name=spot --solvers=dogleg
      --data_dir=${PROJECT_SOURCE_DIR}/data --num_threads=1 --max_time=60)
  set_tests_properties(solver_benchmark_spot_dogleg_reaches_target PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| dogleg \\| chord \\| [^|]+\\| [0-9]+ \\| [^|]+\\| [^|]+\\| [0-9.]+ \\| TARGET_REACHED \\|")
  add_test(NAME make_shapes_names_a_missing_folder
    COMMAND make_shapes ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder)
  set_tests_properties(make_shapes_names_a_missing_folder PROPERTIES
    PASS_REGULAR_EXPRESSION "^make_shapes: .*no-such-folder/ico4.obj: the folder .* does not exist\n$")
endif()
