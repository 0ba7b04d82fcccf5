#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks, then configures and builds
# willmore (Release) into build/.  Safe to run again: it installs only
# missing packages and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ ninja-build pkg-config libeigen3-dev libceres-dev
          libgoogle-glog-dev libgflags-dev libopenmesh-dev libgtest-dev
          libgmock-dev libbenchmark-dev clang libclang-rt-14-dev cppcheck
          clang-format
          python3 python3-matplotlib python3-numpy python3-dev python3-pytest
          pybind11-dev python3-pybind11 libopenblas0-serial)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Debian's interpreter, which has numpy and pytest from the packages above
# (another python3 first on the PATH, as pyenv puts one, may lack them).
# A unity build compiles a few sources as one: Eigen's and Ceres' headers
# are parsed and their templates compiled once for each group instead of
# once for each file (the library's compile time fell to about 40%).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DWILLMORE_WERROR=ON \
  -DCMAKE_UNITY_BUILD=ON -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build --parallel "$(nproc)"
