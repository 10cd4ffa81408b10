#!/usr/bin/env bash
# Benchmark of mesh inputs (issue 36): a ~1-million-triangle binary STL (the
# sphere with six pockets of demold-datasets --sphere-pockets), analyzed in
# fast mode RUNS times with demold's own binary-STL reader and RUNS times
# with OpenMesh's (DEMOLD_OPENMESH_STL=1), the fastest run of each stage
# kept. read_total = read + heal (repairs) + tessellate (patches) + sample
# (PartData: fits, samples, graph); classify_total = bvh + rays + classify;
# features is feature recognition. cpu_s is the process's user + sys time of
# its fastest run; load is the 1-minute load average before the runs: on a
# shared machine the wall times of the stages grow with it.
# Targets: read_total <= 1000 ms, classify_total <= 1000 ms.
# Writes docs/benchmarks/mesh.tsv (or OUT).
# Usage: scripts/bench-mesh.sh [TRIANGLES] [RUNS] [OUT]   (default 1000000 3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
triangles="${1:-1000000}"
runs="${2:-3}"
out="${3:-$root/docs/benchmarks/mesh.tsv}"
build="${DEMOLD_BUILD_DIR:-$root/build}"
[ -x "$build/src/demold" ] || "$root/scripts/build.sh" >/dev/null
exe="$build/src/demold"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
stl="$tmp/sphere_pockets.stl"
"$build/datasets/demold-datasets" --sphere-pockets "$stl" "$triangles" 2>/dev/null

printf 'input\ttriangles\treader\tread\theal\tpatches\tsample\tread_total\tbvh\trays\tclassify\tclassify_total\tfeatures\ttotal\tcpu_s\tpeak_mb\tload\tcommit\n' >"$out"
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
for reader in demold openmesh; do
  load="$(cut -d' ' -f1 /proc/loadavg)"
  for i in $(seq 1 "$runs"); do
    env_var=""
    [ "$reader" = openmesh ] && env_var="DEMOLD_OPENMESH_STL=1"
    env $env_var timeout 120 /usr/bin/time -f '%U %S %M' -o "$tmp/time" \
      "$exe" analyze "$stl" -d +z -q --json "$tmp/r.json"
    read -r user sys mem <"$tmp/time"
    jq -r --arg cpu "$(echo "$user + $sys" | bc)" --arg mem "$mem" '
      .timings_ms as $t | .solids[0] as $s
      | [$t.read, $t.heal, $t.tessellate, $t.sample,
         ($t.read + $t.heal + $t.tessellate + $t.sample + $t.graph),
         $t.bvh, $t.rays, $t.classify, ($t.bvh + $t.rays + $t.classify),
         $s.feature_summary.ms, $t.total, ($cpu | tonumber),
         (($mem | tonumber) / 1024), ($s.triangles | tostring | tonumber? // 0)]
      | map(tostring) | join("\t")' "$tmp/r.json" >>"$tmp/$reader.rows"
  done
  # The fastest run of every column (cpu and memory too).
  awk -F'\t' -v reader="$reader" -v load="$load" -v commit="$commit" \
      -v tris="$(jq '.solids[0].triangles' "$tmp/r.json")" '
    { for (c = 1; c <= 13; ++c) if (NR == 1 || $c < m[c]) m[c] = $c }
    END { printf "sphere_pockets.stl\t%s\t%s", tris, reader
          for (c = 1; c <= 11; ++c) printf "\t%.0f", m[c]
          printf "\t%.2f\t%.0f\t%s\t%s\n", m[12], m[13], load, commit }' \
    "$tmp/$reader.rows" >>"$out"
done
column -t -s $'\t' "$out"
