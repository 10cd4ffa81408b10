#!/bin/bash
# Before/after comparison of two demold binaries on a bounded subset of the
# real corpora (docs/design/local-offsets.md): every part along +x, +y, +z in
# fast, hybrid and exact mode (exact with 2 s a face, 15 s a solid), face
# classes compared face by face. Writes docs/benchmarks/local-offsets-before-after.tsv.
# Usage: scripts/bench-local-offsets.sh BEFORE_BIN AFTER_BIN [WORKDIR]
set -u
BEFORE=$1 AFTER=$2 WORK=${3:-/tmp/bench-local-offsets}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
S=$ROOT/../shared/datasets
[ -d "$S" ] || { echo "no ../shared/datasets" >&2; exit 0; }
PARTS="real2/thor/BaseBoxCover.step real2/trimesh/base_interface_AP214.STEP
real2/pythonocc/example_45_faces.iges real2/voronhw/Power_Panel.step
real2/analysissitus/ANC101.stp real/occt/r103ec.stp real/occt/as1-oc-214-mat.stp
real2/thor/BaseBoxBody.step real2/voronhw/PCB_Cover.step
real2/analysissitus/0083_nist_ctc_01_asme1_ap242_colored.stp real/occt/ec_soapbox-A.stp
real2/ploopy_headphones/DAC-Case-NoLogo.STEP real2/voronhw/V0.2_Toolhead_PCB_Mount.STEP
real2/voron0/VHB_DIN_Mount.STEP real2/ercf/Bearing_Block_Passthrough.step"
mkdir -p "$WORK/before" "$WORK/after"
: > "$WORK/times.tsv"
for p in $PARTS; do
  for d in +x +y +z; do
    for mode in fast hybrid exact; do
      for ver in before after; do
        bin=$BEFORE; [ $ver = after ] && bin=$AFTER
        out=$WORK/$ver/$(basename "$p")_${d}_${mode}.json
        extra=""
        [ $mode = exact ] && extra="--exact-part-timeout 15 --exact-timeout 2"
        s=$(date +%s.%N)
        nice -n 10 timeout 120 "$bin" analyze "$S/$p" -d $d --mode $mode --no-features -q \
          --json "$out" $extra >/dev/null 2>&1
        e=$(date +%s.%N)
        echo -e "$ver\t$(basename "$p")\t$d\t$mode\t$(echo "$e - $s" | bc)" >> "$WORK/times.tsv"
      done
    done
  done
done
python3 - "$WORK" > "$ROOT/docs/benchmarks/local-offsets-before-after.tsv" <<'PY'
import json, os, sys
B = sys.argv[1]
times = {}
for line in open(B + '/times.tsv'):
    f = line.rstrip('\n').split('\t')
    times[tuple(f[:4])] = float(f[4])
print('part\tdirection\tmode\tfaces\tclass_changed\tchanged_area_mm2\toverruled\tsent_before\tsent_after\ts_before\ts_after')
for fn in sorted(os.listdir(B + '/after')):
    part, d, mode = fn[:-5].rsplit('_', 2)
    try:
        a = json.load(open(B + '/after/' + fn)); b = json.load(open(B + '/before/' + fn))
    except Exception:
        continue
    n = ch = ov = sb = sa = 0; area = 0.0
    for xa, xb in zip(a['solids'], b['solids']):
        ov += xa['exact'].get('overruled', 0); sb += xb['exact']['sent']; sa += xa['exact']['sent']
        for fa, fb in zip(xa['faces'], xb['faces']):
            n += 1
            if fa['access'] != fb['access'] or fa['element'] != fb['element']:
                ch += 1; area += fa['area']
    print('%s\t%s\t%s\t%d\t%d\t%.3f\t%d\t%d\t%d\t%.2f\t%.2f' % (part, d, mode, n, ch, area, ov, sb, sa,
          times.get(('before', part, d, mode), 0), times.get(('after', part, d, mode), 0)))
PY
