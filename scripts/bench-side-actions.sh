#!/usr/bin/env bash
# Side actions and parting-line loops over the real corpora (issue 35): per
# part and direction, the side-core features by side action and the parting
# line's loops (closed, planar, open chains), fast mode, one bounded run each.
# Writes docs/benchmarks/side-actions.tsv (one row per part x direction, then
# a TOTAL row per corpus) and prints the totals.
#
# Usage: scripts/bench-side-actions.sh [OUT.tsv] [DIR...]
#   (default docs/benchmarks/side-actions.tsv, ../shared/datasets/real and
#   ../shared/datasets/real2). DEMOLD_BENCH_TIMEOUT (s, default 120) bounds
#   each run; DEMOLD_BENCH_DIRECTIONS overrides "+x -x +y -y +z -z".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/docs/benchmarks/side-actions.tsv}"
shift || true
dirs=("$@")
[ ${#dirs[@]} -gt 0 ] ||
  dirs=("$root/../shared/datasets/real" "$root/../shared/datasets/real2")
exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
[ -x "$exe" ] || { echo "bench-side-actions: build first ($exe)" >&2; exit 1; }
timeout_s="${DEMOLD_BENCH_TIMEOUT:-120}"
read -r -a directions <<< "${DEMOLD_BENCH_DIRECTIONS:-+x -x +y -y +z -z}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

header="corpus	part	direction	status	solids	side_cores	slider	lifter	bump_off	none	verified	loops	closed	planar	open	ms"
echo "$header" > "$tmp/rows"
for dir in "${dirs[@]}"; do
  [ -d "$dir" ] || { echo "bench-side-actions: no folder $dir" >&2; continue; }
  corpus="$(basename "$dir")"
  find "$dir" -type f \( -iname '*.step' -o -iname '*.stp' -o -iname '*.iges' \
    -o -iname '*.igs' -o -iname '*.brep' \) | sort | while read -r f; do
    name="${f#"$dir"/}"
    for d in "${directions[@]}"; do
      set +e
      nice -n 10 timeout "$timeout_s" "$exe" analyze "$f" -d "$d" -q \
        --mode fast --json "$tmp/r.json" 2>"$tmp/err"
      code=$?
      set -e
      if [ $code -ne 0 ]; then
        printf '%s\t%s\t%s\terror %s\t\t\t\t\t\t\t\t\t\t\t\t\n' "$corpus" \
          "$name" "$d" "$code" >> "$tmp/rows"
        continue
      fi
      jq -r --arg c "$corpus" --arg n "$name" --arg d "$d" '
        [.solids[] | .features[] | select(.side_core)] as $sc
        | [.solids[] | .parting_line.loops[]] as $l
        | [$c, $n, $d, "ok", (.solids | length), ($sc | length),
           ([$sc[] | select(.side_action == "slider")] | length),
           ([$sc[] | select(.side_action == "lifter")] | length),
           ([$sc[] | select(.side_action == "bump_off")] | length),
           ([$sc[] | select(.side_action == "none")] | length),
           ([$sc[] | select(.verified)] | length),
           ($l | length), ([$l[] | select(.closed)] | length),
           ([$l[] | select(.closed and .planar)] | length),
           ([$l[] | select(.closed | not)] | length),
           (.timings_ms.total | floor)]
        | map(tostring) | join("\t")' "$tmp/r.json" >> "$tmp/rows"
    done
  done
done
# One TOTAL row per corpus: sums of the numeric columns over its ok runs.
awk -F'\t' 'NR == 1 { print; next } { print } $4 == "ok" {
    runs[$1]++; for (i = 5; i <= 16; ++i) sum[$1, i] += $i }
  $4 != "ok" { errors[$1]++ }
  END { for (c in runs) { printf "%s\tTOTAL\t%d runs, %d errors\tok", c, runs[c], errors[c]
          for (i = 5; i <= 16; ++i) printf "\t%d", sum[c, i]; printf "\n" } }' \
  "$tmp/rows" > "$out"
grep -P '\tTOTAL\t' "$out" | awk -F'\t' '{
  acted = $7 + $8 + $9
  printf "%s: %s | side cores %d: slider %d, lifter %d, bump_off %d, none %d (%.1f %% with an action) | parting loops %d: closed %d (planar %d), open chains %d\n",
    $1, $3, $6, $7, $8, $9, $10, $6 ? 100 * acted / $6 : 0, $12, $13, $14, $15 }'
