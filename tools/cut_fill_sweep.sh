#!/bin/bash
# Holes cut into closed shared meshes, filled by `willmore fill` and by
# CGAL's triangulate_refine_and_fair_hole, each measured against the uncut
# mesh: the check that a fill default holds on holes it was not tuned on.
#
#   tools/cut_fill_sweep.sh [OUT_DIR] [SEEDS] [willmore fill flags...]
#
# OUT_DIR defaults to out/cut-fills, SEEDS to "1 2 3 4" (the seeds the fill's
# choices were tuned on; "5 6 7 8" are held out).  Each of spot, the double
# torus, the torus, the elephant, camel-head and the bunny gets 8 holes of
# about a 3-ring (tools/cut_holes.py --holes=8 --rings=3 --seed=S).  Prints a
# row per fill (mean distance of the patches to the truth as a fraction of
# the diagonal, whether the cotan fair filled it, the report's total time,
# CGAL's distance) and a summary: how many fills are closer than CGAL's,
# and the geometric mean of the ratio to CGAL's distance.  The CGAL side is
# built by tools/build_cgal_tools.sh (it installs libcgal-dev if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/cut-fills}
seeds=${2:-1 2 3 4}
shift $(($# < 2 ? $# : 2))
meshes=../shared/meshes
mkdir -p "$out"
tools/build_cgal_tools.sh >/dev/null
# The mean distance of one filled mesh's patches (fill_accuracy's third
# column), or "-" when it wrote none.
distance() {
  build-cgal/tools/fill_accuracy --original="$1" --truth="$2" "$3" 2>/dev/null |
    awk -F'|' 'NR == 3 {gsub(/ /, "", $4); print $4}'
}
echo "| fill | willmore (mean / diagonal) | by the cotan fair | seconds | CGAL |"
echo "|---|---|---|---|---|"
rows=()
for mesh in spot.obj double-torus.obj torus.obj elephant.off camel-head.off \
    stanford-bunny-zipper.obj; do
  for seed in $seeds; do
    name=${mesh%.*}-$seed
    holes=$out/$name.off
    /usr/bin/env python3 tools/cut_holes.py "$meshes/$mesh" "$holes" \
      --holes=8 --rings=3 --seed="$seed" >/dev/null
    build/willmore fill --input="$holes" --output="$out/$name-willmore.off" \
      --report="$out/$name-willmore.json" --overwrite "$@" >/dev/null 2>&1
    build-cgal/tools/cgal/cgal_fill "$holes" "$out/$name-cgal.off" >/dev/null
    ours=$(distance "$holes" "$meshes/$mesh" "$out/$name-willmore.off")
    theirs=$(distance "$holes" "$meshes/$mesh" "$out/$name-cgal.off")
    report=$(/usr/bin/env python3 -c "import json, sys
d = json.load(open(sys.argv[1]))
print(d['filled_by_fair'], round(d['timings']['total'], 3))" \
      "$out/$name-willmore.json")
    echo "| $name | $ours | ${report% *} | ${report#* } | $theirs |"
    rows+=("$ours $theirs")
  done
done
printf '%s\n' "${rows[@]}" | awk '{n++; if ($1 < $2) closer++; s += log($1 / $2)}
  END {printf "\nwillmore closer than CGAL on %d of %d fills; its distance %.3f times CGAL'"'"'s in geometric mean\n", closer, n, exp(s / n)}'
