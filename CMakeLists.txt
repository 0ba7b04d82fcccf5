cmake_minimum_required(VERSION 3.16)
project(willmore VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The build type is the caller's (tools/setup.sh asks for Release); tests
# and benchmarks are built by default only when willmore is the top-level
# project, so that add_subdirectory(willmore) needs neither GoogleTest nor
# Google Benchmark.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(WILLMORE_TOP_LEVEL ON)
else()
  set(WILLMORE_TOP_LEVEL OFF)
endif()

option(WILLMORE_WERROR "Treat compiler warnings as errors" OFF)
option(WILLMORE_BUILD_TESTS "Build the GoogleTest suite" ${WILLMORE_TOP_LEVEL})
option(WILLMORE_BUILD_BENCHMARKS "Build the benchmark programs in tools/" ${WILLMORE_TOP_LEVEL})
option(WILLMORE_NATIVE "Optimise for this machine's processor (-march=native)" OFF)
option(WILLMORE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WILLMORE_BUILD_CGAL_TOOLS "Build tools/cgal (the CGAL comparison; needs libcgal-dev, slow to compile)" OFF)
option(WILLMORE_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(WILLMORE_BUILD_PYTHON "Build the Python module into python/ (needs pybind11-dev)" ${WILLMORE_TOP_LEVEL})

# Every dependency comes from Debian's packages (see tools/setup.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(glog REQUIRED)
find_package(gflags REQUIRED)
find_package(OpenMesh REQUIRED)
# OpenBLAS ahead of Ceres on the link line.  Debian's Ceres names ATLAS's
# libf77blas in its interface, and a library listed before the libblas
# alternative wins every dgemm_ and dsyrk_ in the process, CHOLMOD's
# supernodal factorisation's included.  Linked first, OpenBLAS takes them:
# one sparse-Cholesky LM iteration on the noisy 41k sphere, 18.9 s of linear
# solver under ATLAS, takes 5.0 s (docs/solvers.md).  Without it (no
# libopenblas0 installed) the build goes on with ATLAS.
find_library(WILLMORE_OPENBLAS NAMES libopenblas.so.0 openblas)
if(WILLMORE_OPENBLAS)
  message(STATUS "BLAS for CHOLMOD and Ceres: ${WILLMORE_OPENBLAS}")
  # Nothing of ours calls it, so the default --as-needed would drop it.
  set(CMAKE_LINK_LIBRARY_USING_no_as_needed
      "LINKER:--push-state,--no-as-needed" "<LINK_ITEM>" "LINKER:--pop-state")
  set(CMAKE_LINK_LIBRARY_USING_no_as_needed_SUPPORTED TRUE)
  set(WILLMORE_OPENBLAS
      "$<BUILD_INTERFACE:$<LINK_LIBRARY:no_as_needed,${WILLMORE_OPENBLAS}>>")
else()
  set(WILLMORE_OPENBLAS "")
  message(STATUS "OpenBLAS not found: CHOLMOD uses ATLAS (slower sparse Cholesky)")
endif()

set(WILLMORE_WARNINGS -Wall -Wextra)
# Neither flag changes a computed value: sqrt need not set errno, and no
# floating-point trap is ever enabled.  Together they let the compiler inline
# sqrt and turn the branch-free diamond kernel into SIMD code.
add_compile_options(-fno-math-errno -fno-trapping-math)
# No fused multiply-adds unless written: the diamond kernel is compiled for
# several instruction sets (willmore_energy.cc) and every one of them must
# give the same bits, while AVX-512 would otherwise contract a * b + c.
add_compile_options(-ffp-contract=off)
if(WILLMORE_NATIVE)
  add_compile_options(-march=native)
endif()
if(WILLMORE_FUZZ)
  # Coverage for libFuzzer in every target, with the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WILLMORE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WILLMORE_WERROR)
  list(APPEND WILLMORE_WARNINGS -Werror)
endif()

# ---------------------------------------------------------------------------
# The library, in two layers, each one CMake target:
#   willmore::energy    mesh input/output, topology (diamonds, rings, loops),
#                       the energy and its derivatives: plain Eigen, no Ceres
#                       or glog in its interface or its code;
#   willmore::willmore  the Ceres problems, the solvers and time integrators,
#                       denoising, restoration, filling, the calls on matrices.
# Public headers are include/willmore; internal ones stay beside their
# sources in src/ and are not installed.
add_library(willmore_energy
  src/polygon_soup.cc
  src/obj_format.cc
  src/off_format.cc
  src/ply_format.cc
  src/stl_format.cc
  src/mesh_validation.cc
  src/mesh_io.cc
  src/atomic_file.cc
  src/topology.cc
  src/edge_flips.cc
  src/willmore_energy.cc
  src/linearized_operator.cc
  src/willmore_hessian.cc
  src/json_writer.cc
  src/shapes.cc
  src/vertex_constraints.cc
  src/vertex_selection.cc
  src/mesh_measures.cc
  src/surface_constraints.cc
  src/mesh_distance.cc
  src/hole_filling.cc
)
target_include_directories(willmore_energy
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(willmore_energy PROPERTIES EXPORT_NAME energy
  POSITION_INDEPENDENT_CODE ON)
add_library(willmore::energy ALIAS willmore_energy)
target_link_libraries(willmore_energy PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore)
target_compile_options(willmore_energy PRIVATE ${WILLMORE_WARNINGS})

add_library(willmore_core
  src/chord_loss.cc
  src/diamond_costs.cc
  src/corner_costs.cc
  src/willmore_problem.cc
  src/solve_summary.cc
  src/semi_implicit.cc
  src/solver_options.cc
  src/ceres_driver.cc
  src/minimizer.cc
  src/cone_point_continuation.cc
  src/tangential_relaxation.cc
  src/surface_minimization.cc
  src/trust_region_newton.cc
  src/nested_dissection.cc
  src/flow.cc
  src/flow_checkpoint.cc
  src/fill_holes.cc
  src/gradient_equations.cc
  src/mean_curvature_flow.cc
  src/solver_comparison.cc
  src/evolver_format.cc
  src/bilaplace_preconditioner.cc
  src/supernodal_cholesky.cc
  src/smoothed_aggregation.cc
  src/denoise.cc
  src/solve_region.cc
  src/restoration.cc
  src/known_patches.cc
  src/surface_of_revolution.cc
  src/classical_smoothing.cc
  src/willmore.cc
)
target_include_directories(willmore_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Exported and installed as willmore::willmore.  Position-independent: the
# Python module links it into a shared object.
set_target_properties(willmore_core PROPERTIES EXPORT_NAME willmore
  POSITION_INDEPENDENT_CODE ON)
add_library(willmore::willmore ALIAS willmore_core)
# CHOLMOD (SuiteSparse, which Ceres needs too): the large sparse Cholesky
# factorisations (src/supernodal_cholesky.h).
find_library(WILLMORE_CHOLMOD NAMES cholmod REQUIRED)
find_path(WILLMORE_CHOLMOD_INCLUDE suitesparse/cholmod.h REQUIRED)
target_include_directories(willmore_core SYSTEM PRIVATE ${WILLMORE_CHOLMOD_INCLUDE})
target_link_libraries(willmore_core PUBLIC willmore_energy ${WILLMORE_OPENBLAS}
                      Ceres::ceres glog::glog PRIVATE ${WILLMORE_CHOLMOD})
target_compile_options(willmore_core PRIVATE ${WILLMORE_WARNINGS})

# ---------------------------------------------------------------------------
# The command-line front end: the commands as a library (the fuzzers use its
# flag checks too) and a thin main().
add_library(willmore_cli STATIC
  src/cli/command_flags.cc
  src/cli/command_registry.cc
  src/cli/energy_command.cc
  src/cli/energy_report.cc
  src/cli/common_flags.cc
  src/cli/solve_flags.cc
  src/cli/selection_flags.cc
  src/cli/constraint_flags.cc
  src/cli/progress_display.cc
  src/cli/minimize_command.cc
  src/cli/flow_command.cc
  src/cli/denoise_command.cc
  src/cli/fill_command.cc
  src/cli/compare_command.cc
  src/cli/python_plots.cc
)
target_link_libraries(willmore_cli PUBLIC willmore_core gflags glog::glog)
# Its headers (internal, like it) include internal ones of the library.
target_include_directories(willmore_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(willmore_cli PRIVATE ${WILLMORE_WARNINGS})

add_executable(willmore src/cli/main.cc)
target_link_libraries(willmore PRIVATE willmore_cli)
target_compile_options(willmore PRIVATE ${WILLMORE_WARNINGS})
set_target_properties(willmore PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# ---------------------------------------------------------------------------
# The installed package: headers, the library, the program, and
# willmoreConfig.cmake, so that a downstream project writes
#   find_package(willmore CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE willmore::willmore)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS willmore_energy willmore_core EXPORT willmoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS willmore RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/willmore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT willmoreTargets NAMESPACE willmore::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/willmore)
configure_package_config_file(cmake/willmoreConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/willmoreConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/willmore)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/willmoreConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/willmoreConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/willmoreConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/willmore)

# ---------------------------------------------------------------------------
# The Python module: `PYTHONPATH=build/python python3 -c "import willmore"`;
# installed beside Debian's own modules (lib/python3/dist-packages).
if(WILLMORE_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  # NO_EXTRAS: no link-time optimisation (a minute of linking for nothing
  # measurable: the work is in the library).
  pybind11_add_module(willmore_python NO_EXTRAS src/python/module.cc)
  set_target_properties(willmore_python PROPERTIES OUTPUT_NAME willmore
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(willmore_python PRIVATE willmore_core)
  target_compile_options(willmore_python PRIVATE ${WILLMORE_WARNINGS})
  install(TARGETS willmore_python
    LIBRARY DESTINATION lib/python3/dist-packages)
endif()

if(WILLMORE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WILLMORE_BUILD_BENCHMARKS)
  add_subdirectory(tools)
endif()
if(WILLMORE_BUILD_CGAL_TOOLS)
  add_subdirectory(tools/cgal)
endif()
if(WILLMORE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
