#!/usr/bin/env bash
# Runs every benchmark (about 1.5 minutes on the 2-core machine) and regenerates the measured tables
# of BENCHMARKS.md from its results:   scripts/bench.sh [BUILD_DIR]   (default BUILD_DIR: build)
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${root_dir}/build}"
"${root_dir}/scripts/setup.sh" "${build_dir}"
results="${build_dir}/bench/results.json"
# The soak (100,000 frames, tens of minutes) runs apart: build/bench/sweepwatch_bench --benchmark_filter=Soak
"${build_dir}/bench/sweepwatch_bench" --benchmark_filter=-Soak --benchmark_counters_tabular=true --benchmark_out="${results}" --benchmark_out_format=json
node "${root_dir}/bench/report.mjs" "${results}" "${root_dir}/BENCHMARKS.md"
