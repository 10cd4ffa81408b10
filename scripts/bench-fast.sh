#!/usr/bin/env bash
# Per-stage benchmark of `demold analyze` over the real corpora, features on.
# Per part: every stage of timings_ms, its total and startup (the process's
# start-up before the analysis, outside total), the wall and CPU time of the
# whole process, ratio = total / (read + tessellate) (what the analysis adds
# to the unavoidable read and mesh) and accounted = (total + startup) / wall
# (the share of the process's wall time that timings_ms explains). Then the
# median and p90 of ratio, the smallest accounted share, and hybrid / fast
# on a bounded subset of the parts.
# Targets (issue 34): fast ratio <= 1.25 at the median and <= 2 at p90;
# hybrid <= 2 x fast at the median; accounted >= 95 % on every part.
#
# The parts: the files of each corpus whose MANIFEST.tsv row reads valid=1 with
# at least one solid
# (every part file when a folder has no MANIFEST.tsv).
# Writes (files that stay): $OUT/fast-stages.tsv, $OUT/hybrid-stages.tsv,
# $OUT/fast-stages-summary.txt; OUT defaults to docs/benchmarks.
#
# Usage: scripts/bench-fast.sh [CORPUS_DIR...]
#   (default ../shared/datasets/real and ../shared/datasets/real2)
# Environment:
#   DEMOLD_EXE      binary to run (default: build/src/demold, built first); it
#                   is copied, so that a rebuild during the run changes nothing
#   BENCH_DIRECTION parting direction (default +z)
#   BENCH_HYBRID    hybrid on every Nth part (default 3; 0: no hybrid run)
#   BENCH_TIMEOUT   seconds per run (default 120)
#   BENCH_OUT       output folder (default docs/benchmarks)
# Run it niced on a quiet machine: parallel builds distort every figure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -gt 0 ]; then
  corpora=("$@")
else
  corpora=("$root/../shared/datasets/real" "$root/../shared/datasets/real2")
fi
direction="${BENCH_DIRECTION:-+z}"
hybrid_every="${BENCH_HYBRID:-3}"
timeout_s="${BENCH_TIMEOUT:-120}"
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

# "corpus<TAB>path" of every valid part.
list_parts() {
  local dir
  for dir in "${corpora[@]}"; do
    [ -d "$dir" ] || { echo "bench-fast: no folder $dir" >&2; exit 1; }
    local name
    name="$(basename "$dir")"
    if [ -f "$dir/MANIFEST.tsv" ]; then
      awk -F'\t' -v d="$dir" -v c="$name" \
        'NR > 1 && $7 ~ /(^| )valid=1( |$)/ && $7 !~ /solids=0 / { print c "\t" d "/" $1 }' \
        "$dir/MANIFEST.tsv"
    else
      find "$dir" -type f \( -iname '*.step' -o -iname '*.stp' \
        -o -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) | sort |
        sed "s|^|$name\t|"
    fi
  done
}

header="corpus	part	mode	exit	solids	faces	read	heal	tessellate	sample	graph	direction	bvh	rays	classify	exact	features	total	startup	wall_ms	cpu_ms	peak_mb	ratio	accounted"

# One analyze run: a row of the table on stdout.
run_part() {
  local corpus=$1 path=$2 mode=$3
  local name="${path#*/datasets/}"
  local a b code
  a=$(date +%s%N)
  set +e
  /usr/bin/time -f '%U %S %M' -o "$tmp/time" "$exe" analyze "$path" \
    -d "$direction" -q --mode "$mode" --timeout "$timeout_s" \
    --json "$tmp/r.json" >/dev/null 2>"$tmp/err"
  code=$?
  set -e
  b=$(date +%s%N)
  local wall_ms=$(((b - a) / 1000000))
  read -r user sys mem_kb < <(tail -n 1 "$tmp/time")
  local cpu_ms
  cpu_ms=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.0f", (u + s) * 1000 }')
  if [ "$code" -ne 0 ] || [ ! -s "$tmp/r.json" ]; then
    printf '%s\t%s\t%s\t%s%s\n' "$corpus" "$name" "$mode" "$code" \
      "$(printf '\t-%.0s' {1..15})	$wall_ms	$cpu_ms	$((mem_kb / 1024))	-	-"
    rm -f "$tmp/r.json"
    return
  fi
  jq -r --arg c "$corpus" --arg n "$name" --arg m "$mode" --argjson code "$code" \
    --argjson wall "$wall_ms" --argjson cpu "$cpu_ms" --argjson mem "$mem_kb" '
    .timings_ms as $t
    | (($t.read + $t.tessellate) | if . > 0 then . else 1 end) as $floor
    | ([$t.read, $t.heal, $t.tessellate, $t.sample, $t.graph, $t.direction,
        $t.bvh, $t.rays, $t.classify, $t.exact, $t.features, $t.total,
        ($t.startup // 0)]
       | map(. * 10 | round / 10)) as $stages
    | [$c, $n, $m, $code, (.solids | length),
       ([.solids[].faces | length] | add // 0)] + $stages +
      [$wall, $cpu, ($mem / 1024 | floor),
       ($t.total / $floor * 1000 | round / 1000),
       (($t.total + ($t.startup // 0)) / $wall * 1000 | round / 1000)]
    | map(tostring) | join("\t")' "$tmp/r.json"
  rm -f "$tmp/r.json"
}

list_parts > "$tmp/parts"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "$header" > "$tmp/fast.tsv"
echo "$header" > "$tmp/hybrid.tsv"
i=0
while IFS=$'\t' read -r corpus path; do
  run_part "$corpus" "$path" fast | tee -a "$tmp/fast.tsv" |
    cut -f2,4,7,9,17,18,19,20,23,24 | tr '\t' ' '
  if [ "$hybrid_every" -gt 0 ] && [ $((i % hybrid_every)) -eq 0 ]; then
    run_part "$corpus" "$path" hybrid >> "$tmp/hybrid.tsv"
  fi
  i=$((i + 1))
done < "$tmp/parts"
cp "$tmp/fast.tsv" "$out/fast-stages.tsv"
[ "$hybrid_every" -gt 0 ] && cp "$tmp/hybrid.tsv" "$out/hybrid-stages.tsv"

python3 - "$out/fast-stages.tsv" "$out/hybrid-stages.tsv" "$hybrid_every" \
  "$direction" "$load_before" "$(cut -d' ' -f1-3 /proc/loadavg)" \
  "$(nproc)" <<'EOF' | tee "$out/fast-stages-summary.txt"
import csv, sys

def rows(path):
    try:
        with open(path) as f:
            return [r for r in csv.DictReader(f, delimiter="\t")]
    except FileNotFoundError:
        return []

def quantile(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)

fast = rows(sys.argv[1])
hybrid = rows(sys.argv[2]) if sys.argv[3] != "0" else []
ok = [r for r in fast if r["exit"] == "0"]
print(f"bench-fast: direction {sys.argv[4]}, features on, parts {len(fast)}, "
      f"analyzed {len(ok)}, failed {len(fast) - len(ok)}; load average "
      f"{sys.argv[5]} at the start, {sys.argv[6]} at the end, "
      f"{sys.argv[7]} cores")
for corpus in sorted({r["corpus"] for r in ok}) + ["all"]:
    sel = [r for r in ok if corpus == "all" or r["corpus"] == corpus]
    ratio = [float(r["ratio"]) for r in sel]
    acc = [float(r["accounted"]) for r in sel]
    print(f"{corpus:6s} n={len(sel):3d}  ratio median {quantile(ratio, .5):.3f} "
          f"p90 {quantile(ratio, .9):.3f}  (targets 1.25, 2)  "
          f"accounted min {min(acc):.3f} median {quantile(acc, .5):.3f} "
          f"(target >= 0.95 on every part)  "
          f"wall median {quantile([float(r['wall_ms']) for r in sel], .5):.0f} ms  "
          f"cpu median {quantile([float(r['cpu_ms']) for r in sel], .5):.0f} ms")
stages = ["read", "heal", "tessellate", "sample", "graph", "direction", "bvh",
          "rays", "classify", "exact", "features", "startup"]
total = sum(float(r["total"]) + float(r["startup"]) for r in ok)
wall = sum(float(r["wall_ms"]) for r in ok)
print("share of the summed total + startup per stage: " + ", ".join(
    f"{s} {sum(float(r[s]) for r in ok) / total:.3f}" for s in stages) +
    f"; outside timings_ms (wall - total - startup) / wall "
    f"{(wall - total) / wall:.3f}")
cls = [float(r["features"]) / max(1e-9, float(r["bvh"]) + float(r["rays"]) +
                                  float(r["classify"])) for r in ok]
print(f"features / (bvh + rays + classify): median {quantile(cls, .5):.3f} "
      f"p90 {quantile(cls, .9):.3f} max {max(cls):.3f} (target <= 1)")
below = [r for r in ok if float(r["accounted"]) < 0.95]
print(f"parts below 95 % accounted: {len(below)}" + "".join(
    f"\n  {r['part']}: total {r['total']} ms, startup {r['startup']} ms, "
    f"wall {r['wall_ms']} ms"
    for r in below))
if hybrid:
    by_part = {r["part"]: r for r in ok}
    pairs = [(float(h["total"]), float(by_part[h["part"]]["total"]))
             for h in hybrid if h["exit"] == "0" and h["part"] in by_part]
    failed = [h["part"] for h in hybrid if h["exit"] != "0"]
    per_part = [h / f for h, f in pairs if f > 0]
    print(f"hybrid on every {sys.argv[3]}th part: n={len(pairs)}, "
          f"failed {len(failed)}; hybrid/fast total median "
          f"{quantile(per_part, .5):.3f} p90 {quantile(per_part, .9):.3f}; "
          f"median hybrid {quantile([p[0] for p in pairs], .5):.0f} ms / "
          f"median fast {quantile([p[1] for p in pairs], .5):.0f} ms (target <= 2)")
EOF
