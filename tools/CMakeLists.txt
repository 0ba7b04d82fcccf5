find_package(benchmark REQUIRED)

add_executable(energy_benchmark energy_benchmark.cc)
target_link_libraries(energy_benchmark PRIVATE willmore_core benchmark::benchmark)
target_compile_options(energy_benchmark PRIVATE ${WILLMORE_WARNINGS})

add_executable(solver_benchmark solver_benchmark.cc)
target_link_libraries(solver_benchmark PRIVATE willmore_core gflags)
target_compile_options(solver_benchmark PRIVATE ${WILLMORE_WARNINGS})

add_executable(make_shapes make_shapes.cc)
target_link_libraries(make_shapes PRIVATE willmore_core)
target_compile_options(make_shapes PRIVATE ${WILLMORE_WARNINGS})

add_executable(fill_accuracy fill_accuracy.cc)
target_link_libraries(fill_accuracy PRIVATE willmore_core gflags)
target_compile_options(fill_accuracy PRIVATE ${WILLMORE_WARNINGS})

add_executable(restoration_benchmark restoration_benchmark.cc)
target_link_libraries(restoration_benchmark PRIVATE willmore_core gflags)
target_compile_options(restoration_benchmark PRIVATE ${WILLMORE_WARNINGS})

add_executable(evolver_benchmark evolver_benchmark.cc)
target_link_libraries(evolver_benchmark PRIVATE willmore_core gflags)
target_compile_options(evolver_benchmark PRIVATE ${WILLMORE_WARNINGS})

add_executable(scaling_benchmark scaling_benchmark.cc)
target_link_libraries(scaling_benchmark PRIVATE willmore_core gflags)
target_compile_options(scaling_benchmark PRIVATE ${WILLMORE_WARNINGS})
