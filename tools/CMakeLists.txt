find_package(benchmark REQUIRED)
# The benchmarks measure internal units too (src/).
include_directories(${PROJECT_SOURCE_DIR}/src)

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
  # An iteration bound, not a time bound, so that the outcome does not depend
  # on the machine's speed (dogleg needs 71 iterations here).
  add_test(NAME solver_benchmark_spot_dogleg_reaches_target
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=$<TARGET_FILE:solver_benchmark>;--case_name=spot;--solvers=dogleg;--data_dir=${PROJECT_SOURCE_DIR}/data;--num_threads=1;--max_time=1e9;--max_iterations=500"
      -DSTATUS=zero
      "-DREGEX=\\| dogleg \\| chord \\| [^|]+\\| [0-9]+ \\| [^|]+\\| [^|]+\\| [0-9.]+ \\| [^|]+\\| TARGET_REACHED \\|"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake)
  add_test(NAME make_shapes_names_a_missing_folder
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=$<TARGET_FILE:make_shapes>;${CMAKE_CURRENT_BINARY_DIR}/no-such-folder"
      -DSTATUS=nonzero
      "-DREGEX=^make_shapes: [^\n]*no-such-folder/ico4.obj: the folder [^\n]* does not exist\n$"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake)
endif()
