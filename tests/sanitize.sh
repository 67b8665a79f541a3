#!/usr/bin/env bash
# tests/sanitize.sh — build everything with AddressSanitizer + UndefinedBehaviorSanitizer
# (plus -fsanitize=float-cast-overflow, which GCC's `undefined` group leaves out) and run the
# whole CTest suite under them. Any sanitizer report aborts its process, so it fails its test.
#   tests/sanitize.sh [BUILD_DIR] [-- CTEST_ARGS...]    default BUILD_DIR: build-sanitize
# Latest clean result and timing: docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-sanitize
if [ $# -gt 0 ] && [ "$1" != "--" ]; then build=$1; shift; fi
[ "${1:-}" = "--" ] && shift

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
jobs=${VBI_JOBS:-$(nproc)}

# RelWithDebInfo: the optimiser of the release build (NDEBUG included) plus line numbers in
# the reports. Benchmarks are not tests: left out.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVBI_SANITIZE=ON -DVBI_BUILD_BENCH=OFF \
      "${launcher[@]}"
cmake --build "$build" -j"$jobs"

# Fail on the first report of either sanitizer, with a stack trace; leaks are reported too.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:print_summary=1
start=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
what="whole suite"
[ $# -gt 0 ] && what="tests selected by: $*"
echo "sanitize: $what clean under ASan + UBSan in $(( $(date +%s) - start )) s (tests only)"
