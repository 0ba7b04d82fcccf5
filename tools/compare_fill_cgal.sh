#!/bin/bash
# Hole filling side by side: `willmore fill` against CGAL's
# triangulate_refine_and_fair_hole, on the shared hole-filling inputs.
#
#   tools/compare_fill_cgal.sh [OUT_DIR]     (default out/compare-fill)
#
# Builds the CGAL tools (tools/build_cgal_tools.sh: installs libcgal-dev if
# missing, about a minute), fills every hole of
# mech-holes-shark.off, elephant-with-holes.off, data/sphere-hole.off and of
# eight holes cut into each of spot, double-torus and torus
# (tools/cut_holes.py) with both, and prints the median times of 5 runs and
# the distances of the patches to the ground truth (elephant.off, the unit
# sphere, the uncut meshes) as fractions of the truth's bounding-box
# diagonal, with the patches that contribute most.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/compare-fill}
meshes=../shared/meshes
mkdir -p "$out"
tools/build_cgal_tools.sh
# Eight holes of about a 2-ring each cut into closed shared meshes, whose
# originals are the truth (tools/cut_holes.py, fixed seed).
cut=(spot.obj double-torus.obj torus.obj)
for mesh in "${cut[@]}"; do
  /usr/bin/env python3 tools/cut_holes.py "$meshes/$mesh" "$out/${mesh%.*}-holes.off" \
    --holes=8 --rings=3 --seed=1 >/dev/null
done
for name in mech-holes-shark elephant-with-holes sphere-hole spot-holes \
    double-torus-holes torus-holes; do
  echo "== $name"
  input=$meshes/$name.off
  [ -f "$input" ] || input=data/$name.off
  [ -f "$input" ] || input=$out/$name.off
  # Each timed 5 times (the times of a 30 ms run vary by a third on a
  # shared machine): the median and the range.
  ours=() theirs=()
  for run in 1 2 3 4 5; do
    build/willmore fill --input=$input --output="$out/$name-willmore.off" \
      --report="$out/$name-willmore.json" --overwrite 2>/dev/null >/dev/null
    ours+=("$(sed -n 's/.*"total": \([0-9.e-]*\).*/\1/p' "$out/$name-willmore.json")")
    cgal=$(build-cgal/tools/cgal/cgal_fill $input "$out/$name-cgal.off")
    theirs+=("$(echo "$cgal" | sed -n 's/.* time \([0-9.e-]*\).*/\1/p')")
  done
  summary() { printf '%s\n' "$@" | sort -g | awk '{t[NR]=$1} END {printf "%.4f s (%.4f-%.4f)", t[3], t[1], t[5]}'; }
  echo "willmore fill: $(summary "${ours[@]}") (triangulation, refinement and fairing)"
  echo "CGAL: $(summary "${theirs[@]}"); $cgal"
done
echo "== distances to the truth"
build-cgal/tools/fill_accuracy --worst_patches=2 --original=$meshes/elephant-with-holes.off \
  --truth=$meshes/elephant.off "$out/elephant-with-holes-willmore.off" \
  "$out/elephant-with-holes-cgal.off"
build-cgal/tools/fill_accuracy --original=data/sphere-hole.off \
  --truth_sphere_radius=1 "$out/sphere-hole-willmore.off" \
  "$out/sphere-hole-cgal.off"
for mesh in "${cut[@]}"; do
  name=${mesh%.*}-holes
  build-cgal/tools/fill_accuracy --original="$out/$name.off" \
    --truth="$meshes/$mesh" "$out/$name-willmore.off" "$out/$name-cgal.off"
done
