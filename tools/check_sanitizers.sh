#!/usr/bin/env bash
# The sanitizer check (docs/sanitizers.md): builds the project and its tests with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer, instrumented for libFuzzer, in a folder of its own (RelWithDebInfo); runs every test
# there with leak detection on; then runs each fuzz target for FUZZ_SECONDS (default 60). Needs the packages of
# tools/install_deps.sh --tests. Exits non-zero on the first failure.
#   bash tools/check_sanitizers.sh [BUILD_DIR] [FUZZ_SECONDS]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build-asan}"
FUZZ_SECONDS="${2:-60}"
command -v clang++ >/dev/null || { echo "check_sanitizers.sh: clang++ not found (tools/install_deps.sh --tests)" >&2; exit 2; }
# the benchmarks and the Python package are left out: the one measures time, the other would need the sanitizers'
# runtime preloaded into the interpreter
CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DROBOSANDBOX_SANITIZE=address,undefined -DROBOSANDBOX_FUZZ=ON \
  -DROBOSANDBOX_BUILD_BENCH=OFF -DROBOSANDBOX_BUILD_PYTHON=OFF
cmake --build "$BUILD" -j"$(nproc)"
# leaks the libraries keep to the end of the process by design are suppressed (tools/lsan.supp); any report of
# the sanitizers fails the test that made it. An allocation too large to meet returns null (or throws bad_alloc
# from new), as without the sanitizer: the code handles it (sim::allocateForBullet), and a test checks that it does
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=1
export LSAN_OPTIONS="suppressions=$ROOT/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# llvmpipe draws on one thread: LeakSanitizer's end-of-process check stops every thread, and Mesa's render threads
# still shutting down then crash its tracer ("Tracer caught signal 11", not a report of the project's code); the
# test that renders with other LP_NUM_THREADS sets its own
export LP_NUM_THREADS="${LP_NUM_THREADS:-1}"
# for the same reason Mesa keeps no shader cache here: its writer is one more thread left running at exit
export MESA_SHADER_CACHE_DISABLE=true
ctest --test-dir "$BUILD" --output-on-failure -j"$(nproc)"
bash "$ROOT/tools/fuzz/run_fuzzers.sh" "$BUILD" "$FUZZ_SECONDS"
