#!/usr/bin/env bash
# The test command (README): installs what is needed, builds, runs every test.
# Tests that use ../shared/datasets/real skip cleanly when it is absent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Warnings fail the build here (CI), not in a developer's own builds.
"$root/scripts/build.sh" -DDEMOLD_WERROR=ON
# No function over 250 lines and no file over 800 in src/, brep/, rays/, mesh/.
python3 "$root/scripts/check-sizes.py" "$root"
build="${DEMOLD_BUILD_DIR:-$root/build}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
