#!/usr/bin/env bash
# Quick start 1: set up, build, and run the bundled scenarios (real CMU motion, real UR5 trajectories).
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"${root_dir}/scripts/setup.sh" "${root_dir}/build"
"${root_dir}/build/apps/sweepwatch" demo --output "${root_dir}/sweepwatch-demo"
