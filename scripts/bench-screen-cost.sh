#!/usr/bin/env bash
# Screening cost per part in core-seconds (user + system time of the
# screener and every worker it reaped) over the valid parts of each corpus,
# fast and hybrid, with workers forked from the screener (the default) and,
# for comparison, executed (--exec-workers). Then the million-part estimate
# in core-hours, per corpus and for the mix of the corpora measured (their
# part counts). Also the start-up of one process: `demold --version` and the
# timings_ms.startup of an analyze run on the smallest part.
# Targets (issue 34): <= 100 core-hours per million parts fast, <= 300 hybrid.
#
# The parts: as scripts/bench-fast.sh (MANIFEST.tsv rows with valid=1 and a
# solid). Writes (files that stay): $OUT/screen-cost.tsv and
# $OUT/screen-cost-summary.txt; OUT defaults to docs/benchmarks.
#
# Usage: scripts/bench-screen-cost.sh [CORPUS_DIR...]
#   (default ../shared/datasets/real and ../shared/datasets/real2)
# Environment: DEMOLD_EXE (binary, copied first; default build/src/demold,
# built first), BENCH_JOBS (screen --jobs, default 2), BENCH_MODES (default
# "fast hybrid"), BENCH_OUT.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -gt 0 ]; then
  corpora=("$@")
else
  corpora=("$root/../shared/datasets/real" "$root/../shared/datasets/real2")
fi
jobs="${BENCH_JOBS:-2}"
modes="${BENCH_MODES:-fast hybrid}"
out="${BENCH_OUT:-$root/docs/benchmarks}"
exe="${DEMOLD_EXE:-}"
if [ -z "$exe" ]; then
  "$root/scripts/build.sh" >/dev/null
  exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp "$exe" "$tmp/demold"
exe="$tmp/demold"
mkdir -p "$out"

echo "corpus	mode	workers	parts	ok	wall_s	core_s	core_s_per_part	core_hours_per_million" \
  > "$tmp/cost.tsv"
smallest=""
for dir in "${corpora[@]}"; do
  name="$(basename "$dir")"
  awk -F'\t' -v d="$dir" 'NR > 1 && $7 ~ /(^| )valid=1( |$)/ &&
    $7 !~ /solids=0 / { print d "/" $1 }' "$dir/MANIFEST.tsv" > "$tmp/$name.txt"
  [ -n "$smallest" ] || smallest="$(awk -F'\t' -v d="$dir" 'NR > 1 &&
    $7 ~ /valid=1/ && $7 !~ /solids=0 / { print $6 "\t" d "/" $1 }' \
    "$dir/MANIFEST.tsv" | sort -n | head -n 1 | cut -f2)"
  n=$(wc -l < "$tmp/$name.txt")
  for mode in $modes; do
    for workers in fork exec; do
      [ "$mode" = fast ] || [ "$workers" = fork ] || continue
      flag=""
      [ "$workers" = exec ] && flag="--exec-workers"
      rm -f "$tmp/s.db"*
      /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$exe" screen "$tmp/$name.txt" \
        -o "$tmp/s.db" -j "$jobs" --mode "$mode" $flag >/dev/null 2>&1 || true
      read -r wall user sys < <(tail -n 1 "$tmp/time")
      ok=$(sqlite3 "$tmp/s.db" "SELECT COUNT(DISTINCT path) FROM part WHERE status = 'ok'")
      sqlite3 -separator '	' "$tmp/s.db" "SELECT '$name', '$mode', '$workers', \
        path, error_code, error FROM part WHERE status != 'ok'" >> "$tmp/errors.tsv"
      awk -v c="$name" -v m="$mode" -v w="$workers" -v n="$n" -v ok="$ok" \
        -v wall="$wall" -v u="$user" -v s="$sys" 'BEGIN {
          core = u + s
          printf "%s\t%s\t%s\t%d\t%d\t%.1f\t%.2f\t%.3f\t%.0f\n", c, m, w, n, ok,
                 wall, core, core / n, core / n * 1e6 / 3600 }' | tee -a "$tmp/cost.tsv"
    done
  done
done
cp "$tmp/cost.tsv" "$out/screen-cost.tsv"
touch "$tmp/errors.tsv"

version_ms=$(perf stat -x, -e task-clock -r 20 "$exe" --version 2>&1 >/dev/null |
  awk -F, '/task-clock/ { printf "%.1f", $1 }' || true)
"$exe" analyze "$smallest" -d +z -q --mode fast --json "$tmp/small.json" 2>/dev/null
startup_ms=$(jq '.timings_ms.startup' "$tmp/small.json")
total_ms=$(jq '.timings_ms.total' "$tmp/small.json")

python3 - "$out/screen-cost.tsv" "$version_ms" "$startup_ms" "$total_ms" \
  "$smallest" "$jobs" "$(cut -d' ' -f1-3 /proc/loadavg)" "$tmp/errors.tsv" <<'EOF' |
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
print(f"screen --jobs {sys.argv[6]}, load average at the end {sys.argv[7]}")
print(f"start-up: demold --version {sys.argv[2]} ms of CPU (perf stat, 20 runs); "
      f"analyze on {sys.argv[5].split('/datasets/')[-1]}: timings_ms.startup "
      f"{float(sys.argv[3]):.0f} ms, total {float(sys.argv[4]):.0f} ms")
for mode, workers in sorted({(r["mode"], r["workers"]) for r in rows}):
    sel = [r for r in rows if r["mode"] == mode and r["workers"] == workers]
    parts = sum(int(r["parts"]) for r in sel)
    core = sum(float(r["core_s"]) for r in sel)
    mix = ", ".join(f"{r['corpus']} {r['parts']} parts "
                    f"{float(r['core_s_per_part']):.3f} core-s/part" for r in sel)
    print(f"{mode:6s} {workers:4s}: {core / parts:.3f} core-s/part over {parts} "
          f"parts ({mix}) -> {core / parts * 1e6 / 3600:.0f} core-hours per "
          f"million parts of this mix (targets: fast 100, hybrid 300)")
errors = [line.rstrip("\n").split("\t") for line in open(sys.argv[8]) if line.strip()]
print(f"error rows: {len(errors)}" + "".join(
    f"\n  {e[0]} {e[1]} {e[2]}: {e[3].split('/datasets/')[-1]}: exit {e[4]}, {e[5]}"
    for e in errors))
EOF
  tee "$out/screen-cost-summary.txt"
