#!/usr/bin/env bash
# Installs every Debian package Suiboku needs. Idempotent: runs `apt-get update` (once) and
# `apt-get install` only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache clang-format clang libclang-rt-14-dev
  libeigen3-dev libassimp-dev nlohmann-json3-dev libssl-dev
  libopencv-dev libopencv-contrib-dev libpng-dev libturbojpeg0-dev
  libnlopt-dev libnlopt-cxx-dev libserialport-dev
  qt6-base-dev libqt6svg6-dev libqt6opengl6-dev qt6-tools-dev qt6-l10n-tools xvfb xauth
  libgtest-dev libgmock-dev libbenchmark-dev libcgal-dev  # CGAL: the scaling benchmarks only
  python3 python3-numpy python3-opencv python3-torch python3-onnx python3-matplotlib libcgal-demo
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "bootstrap: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
