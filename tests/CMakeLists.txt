find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes beside the project (../shared/meshes); tests that need them
# skip when the folder is absent.
get_filename_component(WILLMORE_SHARED_MESHES
  "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)

# The helpers every test shares, compiled once.
add_library(willmore_test_util STATIC test_util.cc bad_meshes.cc)
target_link_libraries(willmore_test_util PUBLIC willmore_energy GTest::gtest)
# Tests sit beside the units they test, internal ones included.
target_include_directories(willmore_test_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(willmore_test_util PRIVATE ${WILLMORE_WARNINGS})

# The tests in two executables, by layer: willmore_energy_tests for
# willmore::energy alone (mesh input, topology, the energy; labelled
# "energy", so that a tree that builds only that layer, as CI's sanitizer
# run does, can run them with ctest -L energy), and willmore_tests for the
# rest.  Few executables let a unity build (CMAKE_UNITY_BUILD, as
# tools/setup.sh configures) parse Eigen, Ceres and GoogleTest once for
# several test files; ctest still runs each test in a process of its own.
function(willmore_tests target)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE willmore_test_util ${ARG_LIBRARIES}
    GTest::gtest_main)
  target_compile_options(${target} PRIVATE ${WILLMORE_WARNINGS})
  target_compile_definitions(${target} PRIVATE
    WILLMORE_SHARED_MESHES="${WILLMORE_SHARED_MESHES}"
    WILLMORE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    WILLMORE_EXECUTABLE="$<TARGET_FILE:willmore>"
    $<$<BOOL:${WILLMORE_SANITIZE}>:WILLMORE_UNDER_SANITIZERS=1>)
  if(ARG_LABEL)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS ${ARG_LABEL})
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

willmore_tests(willmore_energy_tests LABEL energy SOURCES
  diamond_angle_test.cc
  corner_angle_test.cc
  willmore_energy_test.cc
  willmore_hessian_test.cc
  topology_test.cc
  edge_flips_test.cc
  mesh_io_test.cc
  json_writer_test.cc
  hole_filling_test.cc
  surface_constraints_test.cc
  non_orientable_test.cc)
willmore_tests(willmore_tests LIBRARIES willmore_core willmore_cli SOURCES
  linearized_operator_test.cc
  newton_test.cc
  cost_functions_test.cc
  solver_test.cc
  restoration_test.cc
  denoise_test.cc
  classical_smoothing_test.cc
  solve_region_test.cc
  willmore_api_test.cc
  evolver_format_test.cc
  fill_holes_test.cc
  bilaplace_preconditioner_test.cc
  smoothed_aggregation_test.cc
  cli_test.cc
  cli_front_end_test.cc
  constrained_solve_test.cc
  non_orientable_solve_test.cc
  tangential_relaxation_test.cc
  surface_of_revolution_test.cc)
add_dependencies(willmore_tests willmore)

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
# The mesh loader and energy targets need willmore::energy alone.
foreach(name mesh_loader energy flags)
  add_executable(${name}_replay fuzz/${name}_fuzzer.cc fuzz/replay_main.cc)
  if(name STREQUAL "flags")
    target_link_libraries(${name}_replay PRIVATE willmore_cli)
    set(labels "")
  else()
    target_link_libraries(${name}_replay PRIVATE willmore_energy)
    set(labels energy)
  endif()
  target_compile_options(${name}_replay PRIVATE ${WILLMORE_WARNINGS})
  add_test(NAME fuzz_corpus_replay_${name}
    COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
  set_tests_properties(fuzz_corpus_replay_${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "replayed [0-9]+ inputs without a crash"
    LABELS "${labels}")
endforeach()
