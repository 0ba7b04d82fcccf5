# A project outside willmore that uses its installed package, as a user's
# would (tools/run_tests.sh builds and runs it against `cmake --install`).
cmake_minimum_required(VERSION 3.16)
project(willmore_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(willmore CONFIG REQUIRED)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE willmore::willmore)
# The energy layer without the solvers.
add_executable(energy_only energy_only.cc)
target_link_libraries(energy_only PRIVATE willmore::energy)
