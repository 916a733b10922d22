#!/usr/bin/env bash
# Quick start 2: set up, build, and run the whole test suite through ctest.
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"${root_dir}/scripts/setup.sh" "${root_dir}/build"
cd "${root_dir}/build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
