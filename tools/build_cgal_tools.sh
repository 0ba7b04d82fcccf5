#!/bin/bash
# The peers' side of the fill comparisons (tools/compare_fill_cgal.sh,
# tools/cut_fill_sweep.sh): installs libcgal-dev if missing, builds build/
# if it is not there (tools/setup.sh), and builds tools/cgal's cgal_fill and
# fill_accuracy into build-cgal/ (about a minute: CGAL is header-only and
# heavy).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! dpkg -s libcgal-dev >/dev/null 2>&1; then
  apt-get install -y --no-install-recommends libcgal-dev
fi
[ -x build/willmore ] || tools/setup.sh
cmake -S . -B build-cgal -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DWILLMORE_BUILD_TESTS=OFF -DWILLMORE_BUILD_CGAL_TOOLS=ON >/dev/null
cmake --build build-cgal --target cgal_fill fill_accuracy
