#!/usr/bin/env bash
# The test command (README): installs what is needed, builds, runs every test.
# Tests that use ../shared/datasets/real skip cleanly when it is absent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Warnings fail the build here (CI), not in a developer's own builds.
"$root/scripts/build.sh" -DDEMOLD_WERROR=ON
build="${DEMOLD_BUILD_DIR:-$root/build}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
