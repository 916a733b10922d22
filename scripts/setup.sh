#!/usr/bin/env bash
# Installs the Debian 12 packages sweepwatch builds and tests with, then configures and builds it.
# Idempotent: when every package is already installed it only (re)builds, incrementally.
#   scripts/setup.sh [BUILD_DIR]     (default BUILD_DIR: build)
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev nlohmann-json3-dev libyaml-cpp-dev robin-map-dev liburdfdom-dev
  libcli11-dev libspdlog-dev
  libcpp-httplib-dev libssl-dev zlib1g-dev libbrotli-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfcl-dev liboctomap-dev libnanoflann-dev
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless
  pybind11-dev python3-pybind11 python3-numpy python3-dev
  chromium
  clang libclang-rt-14-dev
)

# Node.js and npm bundle the web viewer at build time: Debian's when the machine has none.
if ! command -v npm >/dev/null; then
  PACKAGES+=(nodejs npm)
fi

root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${root_dir}/build}"

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "sweepwatch setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    SUDO=sudo
  else
    SUDO=
  fi
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The web viewer's packages (three.js, uPlot, esbuild; playwright-core for its browser test) from
# the npm registry, exactly as package-lock.json pins them; only when the lock file changed.
web_dir="${root_dir}/web"
stamp="${web_dir}/node_modules/.sweepwatch-installed-lock.json"
if ! cmp -s "${web_dir}/package-lock.json" "${stamp}" 2>/dev/null; then
  echo "sweepwatch setup: installing the viewer's npm packages (npm ci in web/)"
  (cd "${web_dir}" && npm ci --no-audit --no-fund)
  cp "${web_dir}/package-lock.json" "${stamp}"
fi

cmake -S "${root_dir}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=Release
cmake --build "${build_dir}" -j"$(nproc)"
