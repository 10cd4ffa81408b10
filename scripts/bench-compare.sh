#!/usr/bin/env bash
# Benchmark of the exact path (issue 3) over the valid parts of
# ../shared/datasets/real (or DIR): per part and direction, `demold compare`
# with the naive baseline, then the medians of the targets:
#   hybrid vs exact: >= 99.9% of face area agrees, no missed undercut;
#   fast vs exact:   >= 99% of face area agrees;
#   exact / hybrid time >= 30 (median); naive / exact time >= 5 (median).
# Faces the exact path leaves unresolved (timeouts) are out of the
# agreements and counted in "unres"; naive timeouts cap its time (its ratio
# is then a lower bound; "nunres" counts them).
#
# On large parts the naive baseline needs seconds a face: under the exact
# run's budgets it times out on most faces and its time is the budget.
# NAIVE_SAMPLE=N runs it on N faces of each part, evenly spaced, and scales
# its time to all faces (naive_ms is then that estimate), with budgets of
# its own: NAIVE_TIMEOUT (s per face), NAIVE_PART_TIMEOUT (s per solid).
#
# Usage: scripts/bench-compare.sh [DIR]
#   DIRECTIONS="+x -x +y -y +z -z"  EXACT_TIMEOUT=10 (s per face)
#   PART_TIMEOUT=600 (s per solid)   NAIVE=1 (0: skip the baseline)
#   HYBRID_TIMEOUT, HYBRID_PART_TIMEOUT: the hybrid run's own budgets
#   (default: the exact run's), e.g. 1 and 3 for hybrid as it ships against
#   a patient exact reference.
#   NAIVE_SAMPLE=0 (every face), NAIVE_TIMEOUT, NAIVE_PART_TIMEOUT (default:
#   the exact run's budgets).
# Skips cleanly (exit 0) when DIR does not exist.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:-$root/../shared/datasets/real}"
directions="${DIRECTIONS:-+x -x +y -y +z -z}"
face_timeout="${EXACT_TIMEOUT:-10}"
part_timeout="${PART_TIMEOUT:-600}"
naive="${NAIVE:-1}"
if [ ! -d "$dir" ]; then
  echo "bench-compare: no folder $dir, skipped"
  exit 0
fi
exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
[ -x "$exe" ] || "$root/scripts/build.sh" >/dev/null
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
naive_flag=""
[ "$naive" = 1 ] && naive_flag="--exact-naive"
[ "$naive" = 1 ] && [ -n "${NAIVE_SAMPLE:-}" ] &&
  naive_flag="$naive_flag --naive-sample $NAIVE_SAMPLE"
[ "$naive" = 1 ] && [ -n "${NAIVE_TIMEOUT:-}" ] &&
  naive_flag="$naive_flag --naive-timeout $NAIVE_TIMEOUT"
[ "$naive" = 1 ] && [ -n "${NAIVE_PART_TIMEOUT:-}" ] &&
  naive_flag="$naive_flag --naive-part-timeout $NAIVE_PART_TIMEOUT"
hybrid_flags=""
[ -n "${HYBRID_TIMEOUT:-}" ] && hybrid_flags="--hybrid-timeout $HYBRID_TIMEOUT"
[ -n "${HYBRID_PART_TIMEOUT:-}" ] &&
  hybrid_flags="$hybrid_flags --hybrid-part-timeout $HYBRID_PART_TIMEOUT"

# Valid parts: the MANIFEST's valid=1 rows when there is one, else all.
if [ -f "$dir/MANIFEST.tsv" ]; then
  awk -F'\t' 'NR > 1 && $7 ~ /valid=1/ && $7 !~ /solids=0/ { print $1 }' \
    "$dir/MANIFEST.tsv" > "$tmp/parts"
else
  (cd "$dir" && find . -type f \( -iname '*.step' -o -iname '*.stp' -o \
    -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) | sed 's|^\./||' |
    sort) > "$tmp/parts"
fi

printf '%-40s %3s %5s %5s %8s %8s %6s %6s %9s %9s %10s %10s %7s %7s %6s\n' part \
  dir faces unres fastA% hybA% missF missH fast_ms hyb_ms exact_ms naive_ms \
  ex/hyb nv/ex nunres
while read -r name; do
  for d in $directions; do
    set +e
    "$exe" compare "$dir/$name" -d "$d" -q --json "$tmp/c.json" $naive_flag \
      --exact-timeout "$face_timeout" --exact-part-timeout "$part_timeout" \
      $hybrid_flags 2>"$tmp/err"
    code=$?
    set -e
    if [ $code -ne 0 ]; then
      printf '%-40s %3s error %s: %s\n' "$name" "$d" "$code" \
        "$(tail -n 1 "$tmp/err")"
      continue
    fi
    jq -r --arg name "$name" --arg d "$d" '
      [$name, $d, .faces, .exact_unresolved,
       100 * .fast_vs_exact.area_agreement, 100 * .hybrid_vs_exact.area_agreement,
       .fast_vs_exact.missed_undercuts, .hybrid_vs_exact.missed_undercuts,
       .timings_ms.fast, .timings_ms.hybrid, .timings_ms.exact,
       (.naive_estimate_ms // 0), .speedup_exact_over_hybrid,
       (.naive_over_exact // 0), (.naive_unresolved // 0)] | @tsv' \
      "$tmp/c.json" | tee -a "$tmp/rows" | awk -F'\t' '{
        printf "%-40s %3s %5d %5d %8.3f %8.3f %6d %6d %9.0f %9.0f %10.0f %10.0f %7.1f %7.2f %6d\n",
          $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15 }'
  done
done < "$tmp/parts"

[ -s "$tmp/rows" ] || { echo "no part compared"; exit 0; }
median() { sort -g | awk '{a[NR]=$1} END {m=(NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2; printf "%.4g", m}'; }
echo
echo "runs (part x direction): $(wc -l < "$tmp/rows")"
echo "median fast area agreement %:    $(cut -f5 "$tmp/rows" | median)  (target >= 99; min $(cut -f5 "$tmp/rows" | sort -g | head -1))"
echo "median hybrid area agreement %:  $(cut -f6 "$tmp/rows" | median)  (target >= 99.9; min $(cut -f6 "$tmp/rows" | sort -g | head -1))"
echo "missed undercuts fast / hybrid:  $(awk -F'\t' '{f+=$7; h+=$8} END {print f " / " h}' "$tmp/rows")  (hybrid target 0)"
echo "unresolved faces (exact):        $(awk -F'\t' '{u+=$4; n+=$3} END {print u " of " n}' "$tmp/rows")"
echo "median exact/hybrid time:        $(cut -f13 "$tmp/rows" | median)  (target >= 30)"
if [ "$naive" = 1 ]; then
  echo "median naive/exact time:         $(cut -f14 "$tmp/rows" | median)  (target >= 5; naive timeouts $(awk -F'\t' '{u+=$15} END {print u}' "$tmp/rows"))"
fi
# The targets' "median over parts": per part, the times summed over its
# directions, then the median of the parts' ratios.
awk -F'\t' '{h[$1]+=$10; e[$1]+=$11; n[$1]+=$12}
  END {for (p in h) printf "%s\t%.6g\t%.6g\n", p, (h[p] > 0 ? e[p] / h[p] : 0),
                                                (e[p] > 0 ? n[p] / e[p] : 0)}' \
  "$tmp/rows" > "$tmp/parts_ratios"
line="median over parts ($(wc -l < "$tmp/parts_ratios")): exact/hybrid $(cut -f2 "$tmp/parts_ratios" | median)"
[ "$naive" = 1 ] && line="$line, naive/exact $(cut -f3 "$tmp/parts_ratios" | median)"
echo "$line"
# Where exact ran out of its budget, its time is the budget and every ratio
# with it a lower bound: the same medians over the runs it fully resolved.
awk -F'\t' '$4 == 0' "$tmp/rows" > "$tmp/resolved"
if [ -s "$tmp/resolved" ]; then
  line="runs exact fully resolved:       $(wc -l < "$tmp/resolved"); median exact/hybrid $(cut -f13 "$tmp/resolved" | median)"
  [ "$naive" = 1 ] && line="$line, naive/exact $(cut -f14 "$tmp/resolved" | median)"
  echo "$line"
fi
