#!/usr/bin/env bash
# Installs what wbgrasp needs from Debian 12's packages. Idempotent: packages already installed
# are skipped, and apt-get runs only when something is missing. Run as root (or with sudo).
#   scripts/install-deps.sh            build, test and run
#   scripts/install-deps.sh --bench    also Google Benchmark
#   scripts/install-deps.sh --fuzz     also clang and its libFuzzer runtime (scripts/fuzz.sh)
set -euo pipefail

packages=(
  g++ make cmake pkg-config
  libeigen3-dev libboost-dev libboost-graph-dev libnlopt-dev libnlopt-cxx-dev
  libsimbody-dev nlohmann-json3-dev libcli11-dev doctest-dev libnanoflann-dev
  # the teleoperation window's test (tests/tool/demo_teleop_xvfb.sh): a virtual X server, synthetic
  # keys, window queries, and Mesa's software OpenGL for simbody-visualizer
  xvfb xauth xdotool x11-utils libgl1-mesa-dri
)
if [[ "${1:-}" == "--bench" ]]; then packages+=(libbenchmark-dev); fi
if [[ "${1:-}" == "--fuzz" ]]; then packages+=(clang libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then sudo="sudo"; else
    echo "install-deps: missing ${missing[*]}; run as root to install them" >&2
    exit 2
  fi
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
