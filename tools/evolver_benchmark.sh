#!/bin/bash
# Side by side with Surface Evolver: installs Debian's evolver-nox if it is
# missing, builds willmore, and runs build/tools/evolver_benchmark (ico4 and
# the noisy 41k sphere to the same target; see tools/evolver_benchmark.cc).
#   tools/evolver_benchmark.sh [evolver_benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v evolver-nox-d >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends evolver-nox
fi
[ -x build/tools/evolver_benchmark ] || tools/setup.sh
cmake --build build --target evolver_benchmark >/dev/null
exec build/tools/evolver_benchmark "$@"
