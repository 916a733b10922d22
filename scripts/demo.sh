#!/usr/bin/env bash
# Quick start 1: set up, build, and run sweepwatch on the bundled real data.
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"${root_dir}/scripts/setup.sh" "${root_dir}/build"
"${root_dir}/build/apps/sweepwatch" inspect "${root_dir}/data/mocap/cmu/62_08.bvh"
