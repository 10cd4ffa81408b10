#!/usr/bin/env bash
# The main job on bundled data (README): installs, builds, makes the labelled
# parts of datasets/, and analyzes each along its parting direction.
# Tables go to stdout, JSON reports to out/demo/NAME.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build="${DEMOLD_BUILD_DIR:-$root/build}"
out="$root/out/demo"
mkdir -p "$out/parts"
"$build/datasets/demold-datasets" "$out/parts" 2>/dev/null
status=0
while IFS=$'\t' read -r file direction name; do
  [ "$file" = "file" ] && continue
  echo "=== $name (d = $direction)"
  "$build/src/demold" analyze "$out/parts/$file" --direction "$direction" \
    --json "$out/$name.json" || status=$?
done < "$out/parts/catalogue.tsv"
# The same parts as a catalogue: screened into SQLite with thumbnails, then
# summarised as text and as a self-contained HTML page.
rm -f "$out/results.db"*
"$build/src/demold" screen "$out/parts" -o "$out/results.db" --thumbnails || status=$?
"$build/src/demold" report "$out/results.db" --html "$out/html" || status=$?
echo "JSON reports in $out, catalogue in $out/results.db, page $out/html/index.html"
exit $status
