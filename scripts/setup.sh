#!/usr/bin/env bash
# Installs the Debian packages gfxsim needs to build, test and record traces.
# Idempotent: silent when everything is there, one line per missing package otherwise.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libsystemc-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libpng-dev
  libsnappy-dev libassimp-dev
  libosmesa6-dev
  glmark2-data
  python3-matplotlib python3-numpy
)
# Only for re-recording traces (scripts/record_traces.sh), not for building or testing.
RECORD_PACKAGES=(apitrace apitrace-tracers xvfb mesa-utils piglit libglut-dev libgl-dev libglu1-mesa-dev)

want=("${PACKAGES[@]}")
if [[ "${1:-}" == "--record" ]]; then want+=("${RECORD_PACKAGES[@]}"); fi

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

for p in "${missing[@]}"; do echo "setup: installing missing package $p"; done
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/gfxsim-setup.log 2>&1; then
  $SUDO apt-get update -qq >>/tmp/gfxsim-setup.log 2>&1
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >>/tmp/gfxsim-setup.log 2>&1 || {
    echo "setup: apt-get failed; see /tmp/gfxsim-setup.log" >&2; tail -20 /tmp/gfxsim-setup.log >&2; exit 1; }
fi
