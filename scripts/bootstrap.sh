#!/usr/bin/env bash
# Installs every Debian package Suiboku needs: to build, to run, to run every test and the
# README's commands (the validators the tests call are here too, so no check is ever skipped
# for want of a tool). Idempotent: runs `apt-get update` and `apt-get install` only when a
# package is missing. Every name is a real bookworm package, not a virtual one that dpkg never
# reports installed (e.g. qt6-svg-dev, not libqt6svg6-dev).
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git ccache clang-format clang libclang-rt-14-dev
  libeigen3-dev libassimp-dev nlohmann-json3-dev libssl-dev
  libopencv-dev libopencv-contrib-dev libpng-dev libturbojpeg0-dev
  libnlopt-dev libnlopt-cxx-dev libserialport-dev
  qt6-base-dev qt6-svg-dev libqt6opengl6-dev qt6-tools-dev qt6-l10n-tools
  help2man  # the man pages, from each program's --help
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev libcgal-dev  # CGAL: the scaling benchmarks only
  xvfb xauth
  python3 python3-numpy python3-opencv python3-torch python3-onnx python3-matplotlib libcgal-demo
  # the package and the desktop integration: cpack -G DEB, and what install_tree and
  # debian_package check it with
  file dpkg-dev lintian desktop-file-utils libxml2-utils shared-mime-info xdg-utils
  libfile-mimeinfo-perl
)

installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing_packages() {
  local p
  for p in "${packages[@]}"; do installed "$p" || echo "$p"; done
}

mapfile -t missing < <(missing_packages)
if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || {
    echo "bootstrap: need root or sudo to install these missing packages: ${missing[*]}" >&2
    exit 1
  }
  sudo_cmd=(sudo)
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" || {
  echo "bootstrap: apt-get could not install all of: ${missing[*]}" >&2
  for p in "${missing[@]}"; do
    apt-cache show "$p" >/dev/null 2>&1 || echo "bootstrap: no package named $p in the archive" >&2
  done
  exit 1
}
mapfile -t still < <(missing_packages)
if [ ${#still[@]} -ne 0 ]; then
  echo "bootstrap: still not installed after apt-get: ${still[*]}" >&2
  exit 1
fi
echo "bootstrap: all ${#packages[@]} packages present"
