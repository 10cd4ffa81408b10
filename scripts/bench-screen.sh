#!/usr/bin/env bash
# Benchmark of `demold screen` over ../shared/datasets/real (or DIR): parts
# per second with --jobs 1 and --jobs 2, the parallel efficiency, and the
# overhead of screen over the sum of single `demold analyze` runs, then an
# estimate of the core-hours for a one-million-part catalogue.
# Targets (issue 5): efficiency >= 90% at 2 jobs, overhead <= 10%.
# Run it on an idle machine.
#
# Usage: scripts/bench-screen.sh [DIR] [MODE]   (default ../shared/datasets/real, fast)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:-$root/../shared/datasets/real}"
mode="${2:-fast}"
"$root/scripts/build.sh" >/dev/null
exe="${DEMOLD_BUILD_DIR:-$root/build}/src/demold"
[ -d "$dir" ] || { echo "bench-screen: no folder $dir" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }

mapfile -t parts < <(find "$dir" -type f \( -iname '*.step' -o -iname '*.stp' \
  -o -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) | sort)
n=${#parts[@]}
echo "parts: $n, mode: $mode"

# The sum of single analyze runs, one after the other.
t0=$(now)
for f in "${parts[@]}"; do
  "$exe" analyze "$f" -d +z -q --mode "$mode" --json "$tmp/one.json" \
    >/dev/null 2>&1 || true
done
t1=$(now)
single=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')

run_screen() {
  local jobs=$1
  rm -f "$tmp/s.db"*
  local a b
  a=$(now)
  "$exe" screen "$dir" -o "$tmp/s.db" -j "$jobs" --mode "$mode" >/dev/null 2>&1
  b=$(now)
  awk -v a="$a" -v b="$b" 'BEGIN { print b - a }'
}
s1=$(run_screen 1)
s2=$(run_screen 2)

awk -v n="$n" -v single="$single" -v s1="$s1" -v s2="$s2" 'BEGIN {
  printf "sum of single analyze runs: %8.2f s  (%.2f parts/s)\n", single, n / single
  printf "screen --jobs 1:            %8.2f s  (%.2f parts/s)\n", s1, n / s1
  printf "screen --jobs 2:            %8.2f s  (%.2f parts/s)\n", s2, n / s2
  printf "overhead of screen over single runs: %+.1f%%  (target <= 10%%)\n", 100 * (s1 / single - 1)
  printf "parallel efficiency at 2 jobs: %.0f%%  (target >= 90%%)\n", 100 * s1 / (2 * s2)
  core_s = s1 / n
  printf "core-seconds per part: %.3f -> one million parts: %.0f core-hours\n", core_s, core_s * 1e6 / 3600
}'
