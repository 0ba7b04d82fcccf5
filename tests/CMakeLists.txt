find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes beside the project (../shared/meshes); tests that need them
# skip when the folder is absent.
get_filename_component(WILLMORE_SHARED_MESHES
  "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)

# The helpers every test shares, compiled once.
add_library(willmore_test_util STATIC test_util.cc bad_meshes.cc)
target_link_libraries(willmore_test_util PUBLIC willmore_core GTest::gtest)
# Tests sit beside the units they test, internal ones included.
target_include_directories(willmore_test_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(willmore_test_util PRIVATE ${WILLMORE_WARNINGS})

function(willmore_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE willmore_test_util GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${WILLMORE_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    WILLMORE_SHARED_MESHES="${WILLMORE_SHARED_MESHES}"
    WILLMORE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    WILLMORE_EXECUTABLE="$<TARGET_FILE:willmore>"
    $<$<BOOL:${WILLMORE_SANITIZE}>:WILLMORE_UNDER_SANITIZERS=1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

willmore_test(diamond_angle_test)
willmore_test(corner_angle_test)
willmore_test(willmore_energy_test)
willmore_test(linearized_operator_test)
willmore_test(topology_test)
willmore_test(mesh_io_test)
willmore_test(cost_functions_test)
willmore_test(solver_test)
willmore_test(restoration_test)
willmore_test(denoise_test)
willmore_test(classical_smoothing_test)
willmore_test(solve_region_test)
willmore_test(json_writer_test)
willmore_test(willmore_api_test)
willmore_test(evolver_format_test)
willmore_test(hole_filling_test)
willmore_test(bilaplace_preconditioner_test)
willmore_test(cli_test)
willmore_test(cli_front_end_test)
target_link_libraries(cli_front_end_test PRIVATE willmore_cli)
add_dependencies(cli_test willmore)

# The Python module's pytest suite (tests/python), with the interpreter the
# module was built for.
if(WILLMORE_BUILD_PYTHON)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;WILLMORE_EXECUTABLE=$<TARGET_FILE:willmore>")
endif()

# Every fuzz corpus input replayed through its target in this build (the
# plain one and the sanitizer one; no libFuzzer or clang needed).
foreach(name mesh_loader energy flags)
  add_executable(${name}_replay fuzz/${name}_fuzzer.cc fuzz/replay_main.cc)
  target_link_libraries(${name}_replay PRIVATE willmore_cli)
  target_compile_options(${name}_replay PRIVATE ${WILLMORE_WARNINGS})
  add_test(NAME fuzz_corpus_replay_${name}
    COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
  set_tests_properties(fuzz_corpus_replay_${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "replayed [0-9]+ inputs without a crash")
endforeach()
