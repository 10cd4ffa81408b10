#!/usr/bin/env bash
# Benchmark of the fast path over ../shared/datasets/real (or the folder
# given): per part the stage times from the JSON report, the peak memory of
# the process, and ratio = total / (read + tessellate), the share that
# classification adds to the unavoidable read and mesh, and r-heal, the same
# without the validity check (BRepCheck, the "heal" column). Prints a table
# and the medians. Target (issue 2): median ratio <= 1.25. Run it on an idle
# machine: parallel builds distort every figure.
#
# The fast path alone: --mode fast --no-features.
# Usage: scripts/bench-fast.sh [DIR] [DIRECTION]   (default ../shared/datasets/real, +z)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:-$root/../shared/datasets/real}"
direction="${2:-+z}"
"$root/scripts/build.sh" >/dev/null
exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
[ -d "$dir" ] || { echo "bench-fast: no folder $dir" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

printf '%-48s %6s %6s %7s %6s %6s %6s %6s %6s %8s %7s %7s %6s %6s\n' part faces \
  read heal tess sample graph bvh rays classify total peakMB ratio r-heal
ratios=()
find "$dir" -type f \( -iname '*.step' -o -iname '*.stp' -o -iname '*.iges' \
  -o -iname '*.igs' -o -iname '*.brep' \) | sort | while read -r f; do
  name="${f#"$dir"/}"
  set +e
  /usr/bin/time -f '%M' -o "$tmp/mem" "$exe" analyze "$f" -d "$direction" -q \
    --mode fast --no-features \
    --json "$tmp/r.json" 2>"$tmp/err"
  code=$?
  set -e
  if [ $code -ne 0 ]; then
    printf '%-48s error %s: %s\n' "$name" "$code" "$(tail -n 1 "$tmp/err")"
    continue
  fi
  mem_kb=$(tail -n 1 "$tmp/mem")
  jq -r --arg name "$name" --argjson mem "$mem_kb" '
    .timings_ms as $t
    | ([.solids[].faces | length] | add // 0) as $faces
    | [$name, $faces, $t.read, $t.heal, $t.tessellate, $t.sample, $t.graph,
       $t.bvh, $t.rays, $t.classify, $t.total, ($mem / 1024),
       ($t.total / (($t.read + $t.tessellate) | if . > 0 then . else 1 end)),
       (($t.total - $t.heal) / (($t.read + $t.tessellate) | if . > 0 then . else 1 end))]
    | map(tostring) | join("\t")' \
    "$tmp/r.json"
done | tee "$tmp/rows" | awk -F'\t' '
  NF == 14 { printf "%-48s %6d %6.0f %7.0f %6.0f %6.0f %6.0f %6.0f %6.1f %8.0f %7.0f %7.0f %6.2f %6.2f\n",
             $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14; next }
  { print }'

awk -F'\t' 'NF == 14 { print $13 "\t" $11 "\t" $3 + $5 "\t" $14 }' "$tmp/rows" > "$tmp/ratios"
n=$(wc -l < "$tmp/ratios")
if [ "$n" -gt 0 ]; then
  median() { sort -n | awk '{a[NR]=$1} END {m=(NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2; printf "%.3f", m}'; }
  echo
  echo "parts: $n"
  echo "median ratio total/(read+tessellate): $(cut -f1 "$tmp/ratios" | median)  (target <= 1.25)"
  echo "median ratio without the validity check (total-heal)/(read+tessellate): $(cut -f4 "$tmp/ratios" | median)"
  echo "median total ms: $(cut -f2 "$tmp/ratios" | median)"
  echo "median read+tessellate ms: $(cut -f3 "$tmp/ratios" | median)"
fi
