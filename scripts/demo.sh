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
echo "JSON reports in $out"
exit $status
