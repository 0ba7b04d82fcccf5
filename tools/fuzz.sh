#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan, UBSan) into build-fuzz/ and runs
# each for SECONDS (default 600), starting from the seed corpus in
# tests/fuzz/corpus/ and keeping what it finds in BUILD/corpus/ (the
# checked-in seeds are never written).  Two targets run at a time.
#   tools/fuzz.sh [SECONDS] [BUILD]
# With BUILD, a tree configured with -DWILLMORE_FUZZ=ON and built already
# (tools/run_tests.sh builds two targets into build-sanitize/), the targets
# built there run and nothing is built.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
build="${2:-}"
if [ -z "$build" ]; then
  build=build-fuzz
  CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
    -DWILLMORE_FUZZ=ON -DWILLMORE_BUILD_TESTS=OFF -DWILLMORE_BUILD_BENCHMARKS=OFF -DWILLMORE_BUILD_PYTHON=OFF >/dev/null
  cmake --build build-fuzz --parallel "$(nproc)"
fi
mkdir -p "$build/artifacts"
run() {
  local name="$1"
  if [ ! -x "$build/tests/fuzz/${name}_fuzzer" ]; then
    echo "fuzz: $name: not built in $build, skipped"
    return 0
  fi
  mkdir -p "$build/corpus/$name"
  "$build/tests/fuzz/${name}_fuzzer" "$build/corpus/$name" "tests/fuzz/corpus/$name" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$name"- > "$build/$name.log" 2>&1 &&
    echo "fuzz: $name: $(grep -E 'stat::number_of_executed_units' "$build/$name.log" | tail -1) in ${seconds}s, no crash" ||
    { echo "fuzz: $name FAILED, see $build/$name.log"; tail -30 "$build/$name.log"; return 1; }
}
status=0
run mesh_loader & p1=$!
run energy & p2=$!
wait $p1 || status=1
wait $p2 || status=1
run flags || status=1
exit $status
