#!/usr/bin/env bash
# Scores fast, hybrid and exact against the independent reference (issue
# 31) on every valid part of each corpus folder, along each direction:
#   demold analyze --mode M (fast, hybrid, exact: bounded budgets)
#   demold reference (also checking every release the modes mark verified)
#   scripts/score-reference.py (area in the reference's class, missed
#   undercut faces, verified releases the reference finds free)
# Writes docs/benchmarks/reference-<corpus>.tsv (one row per part, direction
# and mode, the null answer "all accessible" included) and
# docs/benchmarks/reference-summary.tsv (per mode over all rows); with
# other DIRECTIONS than the six, both names end in them (-+z.tsv).
#
# Usage: scripts/bench-reference.sh [DIR ...]
#   (default ../shared/datasets/real ../shared/datasets/real2)
#   DIRECTIONS="+x -x +y -y +z -z"   RUN_TIMEOUT=180 (s, any one run)
#   EXACT_TIMEOUT=5 (s per face)      EXACT_PART_TIMEOUT=60 (s per solid)
#   REF_SAMPLES=32 (fewest points per face)  MODES="fast hybrid exact"
#   REF_SOLID_SAMPLES=10000 (points per solid, spread by area)
#   OUT=docs/benchmarks (where the tables go)  TAG=reference (file prefix)
# A run that fails or times out writes an "error" row. Skips cleanly (exit
# 0) when no folder exists. Long: run it with nice -n 10 in the background.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -gt 0 ]; then dirs=("$@"); else
  dirs=("$root/../shared/datasets/real" "$root/../shared/datasets/real2"); fi
directions="${DIRECTIONS:-+x -x +y -y +z -z}"
run_timeout="${RUN_TIMEOUT:-180}"
face_timeout="${EXACT_TIMEOUT:-5}"
part_timeout="${EXACT_PART_TIMEOUT:-60}"
samples="${REF_SAMPLES:-32}"
solid_samples="${REF_SOLID_SAMPLES:-10000}"
modes="${MODES:-fast hybrid exact}"
out="${OUT:-$root/docs/benchmarks}"
tag="${TAG:-reference}"
exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
score="$root/scripts/score-reference.py"
[ -x "$exe" ] || "$root/scripts/build.sh" >/dev/null
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
header="part	dir	mode	faces	ref_unknown	area_agree_pct	missed	ref_undercuts	releases_verified	releases_free	mode_ms	ref_ms	missed_faces	unfree_releases"
tables=()
for dir in "${dirs[@]}"; do
  if [ ! -d "$dir" ]; then
    echo "bench-reference: no folder $dir, skipped"
    continue
  fi
  corpus="$(basename "$dir")"
  # Six directions: reference-<corpus>.tsv; fewer: named after them.
  table="$out/$tag-$corpus.tsv"
  [ "$directions" = "+x -x +y -y +z -z" ] ||
    table="$out/$tag-$corpus-$(echo $directions | tr -d ' ').tsv"
  tables+=("$table")
  echo "$header" > "$table"
  if [ -f "$dir/MANIFEST.tsv" ]; then
    awk -F'\t' 'NR > 1 && $7 ~ /valid=1/ && $7 !~ /solids=0/ { print $1 }' \
      "$dir/MANIFEST.tsv" > "$tmp/parts"
  else
    (cd "$dir" && find -L . -type f \( -iname '*.step' -o -iname '*.stp' -o \
      -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) |
      sed 's|^\./||' | sort) > "$tmp/parts"
  fi
  while read -r name; do
    for d in $directions; do
      reports=()
      for m in $modes; do
        rm -f "$tmp/$m.json"
        extra=""
        [ "$m" != fast ] && extra="--exact-timeout $face_timeout --exact-part-timeout $part_timeout"
        timeout -k 5 "$run_timeout" "$exe" analyze "$dir/$name" -d "$d" \
          --mode "$m" -q --json "$tmp/$m.json" --timeout "$run_timeout" \
          $extra 2>"$tmp/err"
        code=$?
        if [ $code -eq 0 ] && [ -s "$tmp/$m.json" ]; then
          reports+=("$tmp/$m.json")
        else
          printf '%s\t%s\t%s\terror %s: %s\n' "$name" "$d" "$m" "$code" \
            "$(tail -n 1 "$tmp/err" | tr '\t' ' ')" >> "$table"
        fi
      done
      rel=()
      for r in "${reports[@]}"; do rel+=(--releases "$r"); done
      timeout -k 5 "$run_timeout" "$exe" reference "$dir/$name" -d "$d" -q \
        --samples-per-face "$samples" --samples-per-solid "$solid_samples" --json "$tmp/ref.json" \
        --timeout "$run_timeout" "${rel[@]}" 2>"$tmp/err"
      code=$?
      if [ $code -ne 0 ]; then
        printf '%s\t%s\treference\terror %s: %s\n' "$name" "$d" "$code" \
          "$(tail -n 1 "$tmp/err" | tr '\t' ' ')" >> "$table"
        continue
      fi
      python3 "$score" score "$tmp/ref.json" "${reports[@]}" --part "$name" \
        --dir "$d" | tee -a "$table" | awk -F'\t' '{
          printf "%-50s %3s %-7s %5d faces %9.4f %% missed %3d verified %3d free %3d %8.0f ms ref %8.0f ms\n",
            $1, $2, $3, $4, $6, $7, $9, $10, $11, $12 }'
    done
  done < "$tmp/parts"
done
[ ${#tables[@]} -gt 0 ] || exit 0
summary="$out/$tag-summary.tsv"
[ "$directions" = "+x -x +y -y +z -z" ] ||
  summary="$out/$tag-summary-$(echo $directions | tr -d ' ').tsv"
python3 "$score" summary "${tables[@]}" | tee "$summary"
