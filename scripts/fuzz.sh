#!/usr/bin/env bash
# Fuzz benchmark (issue: untrusted files): seeded mutants of the labelled
# parts (STEP, BREP, IGES) and of the real parts in ../shared/datasets (when
# present) through `demold analyze --mode fast`. Writes one row per mutant to
# docs/benchmarks/fuzz.tsv and the summary to docs/benchmarks/fuzz-summary.txt;
# exits 1 when any run died by a signal, ended in an internal error, overran
# its limit or wrote bad JSON (kept in out/fuzz-bad/ to reproduce).
#   scripts/fuzz.sh [COUNT] [SEED]      (default 2000 mutants, seed 1)
# Environment: JOBS (default: cores), TIMEOUT (30 s), READ_TIMEOUT (10 s),
# DEMOLD_EXE (default: the build's demold).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" >/dev/null
build="${DEMOLD_BUILD_DIR:-$root/build}"
count="${1:-2000}"
seed="${2:-1}"
parts="$root/out/fuzz-parts"
rm -rf "$parts" && mkdir -p "$parts"
"$build/datasets/demold-datasets" "$parts" --formats step,brep,iges 2>/dev/null
rm -f "$parts"/*.json "$parts"/catalogue.tsv
inputs=("$parts")
for corpus in real real2; do
  [ -d "$root/../shared/datasets/$corpus" ] && inputs+=("$root/../shared/datasets/$corpus")
done
mkdir -p "$root/docs/benchmarks"
status=0
"$build/tests/fuzz/demold-fuzz" --demold "${DEMOLD_EXE:-$build/src/demold}" \
  --out "$root/docs/benchmarks/fuzz.tsv" --count "$count" --seed "$seed" \
  --jobs "${JOBS:-$(nproc)}" --timeout "${TIMEOUT:-30}" \
  --read-timeout "${READ_TIMEOUT:-10}" --keep "$root/out/fuzz-bad" \
  "${inputs[@]}" | tee "$root/docs/benchmarks/fuzz-summary.txt" || status=$?
# Relative paths in the table: it is kept in the repository.
sed -i "s|$root/\.\./shared/|../shared/|g; s|$root/||g" "$root/docs/benchmarks/fuzz.tsv"
{
  echo "command: scripts/fuzz.sh $count $seed (JOBS=${JOBS:-$(nproc)} TIMEOUT=${TIMEOUT:-30} READ_TIMEOUT=${READ_TIMEOUT:-10})"
  echo "commit: $(git -C "$root" rev-parse --short HEAD)"
  echo "by mutation and verdict:"
  awk -F'\t' 'NR > 1 { split($4, m, "+"); n[m[1] "\t" $8]++ } END { for (k in n) print "  " k "\t" n[k] }' \
    "$root/docs/benchmarks/fuzz.tsv" | sort
} >> "$root/docs/benchmarks/fuzz-summary.txt"
exit $status
