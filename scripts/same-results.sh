#!/usr/bin/env bash
# Shows that a change keeps demold's results: the JSON reports of one binary,
# recorded once, against those of another, byte for byte apart from what is
# not a result (every "ms" and "*_ms" key, timings_ms among them, and the
# directory of "input"), dropped by one rule when each report is stored.
#
#   scripts/same-results.sh record DIR [BIN]   write DIR/<run>.json
#   scripts/same-results.sh compare DIR [BIN]  run BIN again, diff with DIR
#
# BIN defaults to build/src/demold. The runs: every labelled part written by
# demold-datasets (along its own direction), and every valid part of
# ../shared/datasets/real and real2 (per MANIFEST.tsv) along +x -x +y -y +z -z.
# MODES="fast hybrid" (default fast), CORPORA (default both shared folders),
# DIRECTIONS (default the six), RUN_TIMEOUT=120 s, JOBS=2.
# A run that fails records its exit code and last stderr line instead, so a
# failure is compared like a report. Hybrid and exact runs whose exact path
# met its time budget can differ from run to run: those differences are
# listed apart ("budget") and do not fail the comparison.
# Exit 0 when every run matches, 1 otherwise; the list of differing runs is
# printed and written to DIR/compare.txt.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
action="${1:-}"
dir="${2:-}"
if [ -z "$action" ] || [ -z "$dir" ]; then
  sed -n '2,20p' "$0"
  exit 2
fi
exe="${3:-$root/build/src/demold}"
datasets_exe="$(dirname "$exe")/../datasets/demold-datasets"
[ -x "$datasets_exe" ] || datasets_exe="$root/build/datasets/demold-datasets"
modes="${MODES:-fast}"
directions="${DIRECTIONS:-+x -x +y -y +z -z}"
corpora="${CORPORA:-$root/../shared/datasets/real $root/../shared/datasets/real2}"
run_timeout="${RUN_TIMEOUT:-120}"
jobs="${JOBS:-2}"
case "$action" in record | compare) ;; *)
  echo "same-results: unknown action '$action' (record or compare)" >&2
  exit 2 ;;
esac
out="$dir"
[ "$action" = compare ] && out="$dir/new"
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The run list: NAME<TAB>FILE<TAB>DIRECTION<TAB>MODE.
# The labelled parts are written once, at record, and read again at compare,
# so both binaries read the same files (and name the same paths).
[ "$action" = record ] && "$datasets_exe" "$dir/labelled" > /dev/null 2>&1
tail -n +2 "$dir/labelled/catalogue.tsv" | while IFS=$'\t' read -r file d name; do
  for m in $modes; do
    printf 'labelled-%s-%s\t%s\t%s\t%s\n' "$name" "$m" "$dir/labelled/$file" "$d" "$m"
  done
done > "$tmp/runs"
for corpus in $corpora; do
  [ -f "$corpus/MANIFEST.tsv" ] || continue
  tag="$(basename "$corpus")"
  awk -F'\t' 'NR > 1 && $7 ~ /valid=1/ && $7 !~ /solids=0/ { print $1 }' \
    "$corpus/MANIFEST.tsv" | while read -r name; do
    for d in $directions; do
      for m in $modes; do
        key="$tag-$(echo "$name" | tr '/ ' '__')$d-$m"
        printf '%s\t%s\t%s\t%s\n' "$key" "$corpus/$name" "$d" "$m"
      done
    done
  done >> "$tmp/runs"
done

run_one() {
  local key="$1" file="$2" d="$3" m="$4" exe="$5" out="$6" timeout_s="$7"
  local json="$out/$key.json.raw"
  timeout -k 5 "$timeout_s" "$exe" analyze "$file" -d "$d" --mode "$m" -q \
    --json "$json" 2> "$out/$key.err"
  local code=$?
  if [ $code -eq 0 ] && [ -s "$json" ]; then
    python3 -c '
import json, os, sys
# What is not a result: every "ms" and "*_ms" key (timings_ms among them)
# and the directory of "input" (a copied DIR, another checkout of ../shared).
def strip(v):
    if isinstance(v, dict):
        return {k: (os.path.basename(x) if k == "input" and isinstance(x, str)
                    else strip(x))
                for k, x in v.items() if k != "ms" and not k.endswith("_ms")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
r = strip(json.load(open(sys.argv[1])))
json.dump(r, open(sys.argv[2], "w"), indent=1, sort_keys=True)
' "$json" "$out/$key.json"
  else
    printf '{"exit": %d, "error": %s}\n' "$code" \
      "$(tail -n 1 "$out/$key.err" | python3 -c 'import json,sys; print(json.dumps(sys.stdin.read().strip()))')" \
      > "$out/$key.json"
  fi
  rm -f "$json" "$out/$key.err"
}
export -f run_one
total=$(wc -l < "$tmp/runs")
echo "same-results: $action, $total runs with $exe"
awk -F'\t' -v exe="$exe" -v out="$out" -v t="$run_timeout" \
  '{ print $1; print $2; print $3; print $4; print exe; print out; print t }' \
  "$tmp/runs" | xargs -d '\n' -n 7 -P "$jobs" bash -c 'run_one "$@"' run_one

[ "$action" = record ] && { echo "same-results: recorded $total runs in $dir"; exit 0; }

differ=0
budget=0
: > "$dir/compare.txt"
while IFS=$'\t' read -r key file d m; do
  if ! cmp -s "$dir/$key.json" "$out/$key.json"; then
    if grep -q '"timed_out": *[1-9]\|exact_timeout\|exact_type_timeout' \
      "$dir/$key.json" "$out/$key.json" 2>/dev/null; then
      echo "budget	$key" >> "$dir/compare.txt"
      budget=$((budget + 1))
    else
      echo "differs	$key" >> "$dir/compare.txt"
      differ=$((differ + 1))
    fi
  fi
done < "$tmp/runs"
cat "$dir/compare.txt"
echo "same-results: $((total - differ - budget)) of $total runs identical, $differ differ, $budget differ where a time budget was met"
[ $differ -eq 0 ]
