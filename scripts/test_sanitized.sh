#!/usr/bin/env bash
# The sanitizer job: configures a clang++ tree with AddressSanitizer and UndefinedBehaviorSanitizer
# (any UB aborts its test), the libFuzzer harnesses of fuzz/ included, builds it and runs ctest in
# it. ROBUSTNESS.md says what is covered and how long it takes.
# Needs the packages of scripts/setup.sh (clang and libclang-rt-14-dev among them).
#   scripts/test_sanitized.sh [--ci] [--build-only] [BUILD_DIR] [CTEST_ARG...]
#   (default BUILD_DIR: build-sanitize; --build-only configures and builds the scope, runs no test)
# Without --ci: the whole suite — GoogleTest, CLI, structure and package tests, the fuzz regression
#   corpus and the short bounded fuzz runs (label `fuzz`).
# With --ci (what .ci/run calls): the fuzz regressions and bounded runs, and the unit tests of the
#   modules that read, parse, compute geometry and serve the viewer (the labels in `ci_tests`
#   below); the replay-heavy executables (test_monitor, test_scenario, test_sim, test_alloc) and
#   the CLI and package tests run in the Release suite only: under the sanitizers they are most
#   of the job's time (ROBUSTNESS.md) and exercise the same code as the unit tests and fuzzers.
# e.g. scripts/test_sanitized.sh build-sanitize -LE fuzz   (everything but the bounded fuzz runs)
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scope=full
fuzz_seconds=20  # each bounded fuzz run (label fuzz); CI's are shorter: ROBUSTNESS.md, "Fuzzing"
build_only=false
while [[ "${1:-}" == --* ]]; do
  case "$1" in
    --ci) scope=ci; fuzz_seconds=6 ;;
    --build-only) build_only=true ;;
    *) echo "test_sanitized.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
build_dir="${1:-${root_dir}/build-sanitize}"
shift $(($# > 0 ? 1 : 0))
jobs=2  # the CI machine and the shared development machine have 2 cores
ci_tests=(test_core test_skeleton test_io test_human test_robot test_prediction test_sweep test_eval test_net test_viewer test_dds)

# Release's optimisation with line tables, so that a report names file and line; every file
# compiled on its own (no unity batches: CMakeLists.txt), so that each still builds on its includes;
# the GoogleTest lists read when ctest starts, not after each link: .ci/run builds this tree at the
# lowest priority, where a test program's listing could outlast gtest_discover_tests' 60 s.
cmake -S "${root_dir}" -B "${build_dir}" \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DSWEEPWATCH_SANITIZE=address,undefined \
  -DSWEEPWATCH_BUILD_FUZZERS=ON -DSWEEPWATCH_FUZZ_SECONDS="${fuzz_seconds}" \
  -DSWEEPWATCH_BUILD_PYTHON=OFF -DSWEEPWATCH_UNITY_BUILD=OFF \
  -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST \
  -DSWEEPWATCH_BUILD_BENCHMARKS=OFF
if [[ "${scope}" == "ci" ]]; then
  cmake --build "${build_dir}" -j"${jobs}" --target fuzzers "${ci_tests[@]}"
else
  cmake --build "${build_dir}" -j"${jobs}"
fi
if [[ "${build_only}" == true ]]; then
  exit 0
fi

# detect_leaks: LeakSanitizer on (the default on x86-64 Linux, said here so that it stays on);
# halt_on_error and print_stacktrace so that the first report fails the test with its stack.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=${root_dir}/fuzz/lsan.supp}"  # urdfdom's own leak: see the file

# One test is left out of the whole suite: viewer.browser plays a scenario in real time through the
# live viewer and waits 60 s of wall time for its stop; the sanitized monitor runs slower than real
# time (measured: 3.9 of the 6.4 scenario seconds in 60 s), so it cannot pass for a reason that is
# not a bug. The server and feed code it drives run under the sanitizers in test_viewer. The
# timeout is longer than the Release suite's: the replay-heavy tests run several times slower
# (HotPath.NoAllocationPerFrameInSteadyState took 763 s).
cd "${build_dir}"
if [[ "${scope}" == "ci" ]]; then
  labels="$(IFS='|'; echo "fuzz|fuzz-regression|${ci_tests[*]}")"
  ctest --output-on-failure -j"${jobs}" --timeout 1800 -L "^(${labels})\$" "$@"
else
  ctest --output-on-failure -j"${jobs}" --timeout 1800 -E '^viewer\.browser$' "$@"
fi
