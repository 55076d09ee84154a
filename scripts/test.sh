#!/usr/bin/env bash
# Builds ktc (installing dependencies if missing), its API reference (Doxygen, warnings are
# errors), and runs the whole test suite twice: a Release build, and an AddressSanitizer +
# UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
stage() { echo "== test.sh: $1 (at ${SECONDS} s)"; }
stage "dependencies"
scripts/install-deps.sh
jobs="$(nproc)"
stage "Release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
stage "API reference"
cmake --build build --target docs   # the API reference; doxygen warnings are errors
stage "Release tests"
ctest --test-dir build -j"$jobs" --output-on-failure
stage "sanitizer build"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DKTC_SANITIZE=ON -DKTC_BUILD_BENCH=OFF -DKTC_BUILD_TOOLS=OFF \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1"  # -g1: line tables for the sanitizers' stack traces, half the compile time of -g
cmake --build build-asan -j"$jobs"
stage "sanitizer tests"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan -j"$jobs" --output-on-failure
stage "done"
