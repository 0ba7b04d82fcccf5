#!/usr/bin/env bash
# The whole test suite: set-up and Release build (tools/setup.sh), static
# analysis of src/ (tools/static_analysis.sh), the suite (the Python
# module's pytest suite included), a downstream project built against the
# installed package (tests/downstream) and the installed Python module,
# then the sanitizers and a fuzz smoke (below).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/static_analysis.sh
ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"
# The installed package, used by a project outside the tree as a user's
# would: find_package(willmore), willmore::willmore, willmore::Energy(V, F).
rm -rf build/install build/downstream
cmake --install build --prefix build/install >/dev/null
cmake -S tests/downstream -B build/downstream -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PWD/build/install" -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" >/dev/null
cmake --build build/downstream >/dev/null
build/downstream/downstream
build/downstream/energy_only
# The installed Python module, imported from the install tree alone.
PYTHONPATH="$PWD/build/install/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import willmore, numpy; V, F = willmore.read_mesh('data/ico4.obj'); assert willmore.energy(V, F)['W'] > 0"
# The sanitizers (clang's AddressSanitizer and UndefinedBehaviorSanitizer,
# with libFuzzer's coverage) on willmore::energy: mesh input, topology and
# the energy, where untrusted files meet index arithmetic.  Its tests, the
# corpus replays, and a 20-second fuzz smoke of its two targets, all from
# one tree, so that the whole of this script stays within CI's ten minutes
# on two cores.  WILLMORE_FULL_SANITIZERS=1 builds everything sanitized
# instead (the solvers, the command line and its tests; about twelve more
# minutes) and fuzzes the flags target too.  WILLMORE_SKIP_SANITIZERS=1 and
# WILLMORE_SKIP_FUZZ=1 skip the parts.
if [ "${WILLMORE_SKIP_SANITIZERS:-0}" != 1 ]; then
  if [ "${WILLMORE_FULL_SANITIZERS:-0}" = 1 ]; then
    # -O1 without debug info: a third of the compile time of
    # RelWithDebInfo, and the sanitizers still name the functions.
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
      -DWILLMORE_SANITIZE=ON -DWILLMORE_WERROR=ON -DWILLMORE_BUILD_BENCHMARKS=OFF \
      -DWILLMORE_BUILD_PYTHON=OFF >/dev/null
    cmake --build build-asan --parallel "$(nproc)"
    ctest --test-dir build-asan --output-on-failure --timeout 600 -j "$(nproc)"
    if [ "${WILLMORE_SKIP_FUZZ:-0}" != 1 ]; then tools/fuzz.sh 10; fi
  else
    CXX=clang++ cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=None \
      -DCMAKE_CXX_FLAGS=-O1 -DCMAKE_UNITY_BUILD=ON -DWILLMORE_SANITIZE=ON -DWILLMORE_FUZZ=ON \
      -DWILLMORE_WERROR=ON -DWILLMORE_BUILD_BENCHMARKS=OFF -DWILLMORE_BUILD_PYTHON=OFF >/dev/null
    cmake --build build-sanitize --parallel "$(nproc)" --target willmore_energy_tests \
      mesh_loader_replay energy_replay mesh_loader_fuzzer energy_fuzzer
    ctest --test-dir build-sanitize -L energy --output-on-failure --timeout 600 -j "$(nproc)"
    if [ "${WILLMORE_SKIP_FUZZ:-0}" != 1 ]; then tools/fuzz.sh 10 build-sanitize; fi
  fi
fi
