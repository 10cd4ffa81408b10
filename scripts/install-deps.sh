#!/usr/bin/env bash
# Installs every build and test dependency of demold from Debian 12 packages.
# Idempotent: does nothing (and prints nothing) when everything is present.
# chromium runs the HTML report's browser test (tests/report/test_visual_cli.cpp);
# libjs-three is the 3D viewer the HTML report copies next to its pages.
set -euo pipefail

PKGS=(
  build-essential cmake pkg-config
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev
  libembree-dev libopenmesh-dev libeigen3-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libsqlite3-dev libstb-dev libtinygltf-dev
  jq time sqlite3 slurm-wlm munge python3
  chromium libjs-three
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
