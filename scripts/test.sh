#!/usr/bin/env bash
# Builds ktc (installing dependencies if missing), its API reference (Doxygen, warnings are
# errors), and runs the whole test suite twice: a Release build, and an AddressSanitizer +
# UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs="$(nproc)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
cmake --build build --target docs   # the API reference; doxygen warnings are errors
ctest --test-dir build -j"$jobs" --output-on-failure
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DKTC_SANITIZE=ON -DKTC_BUILD_BENCH=OFF -DKTC_BUILD_TOOLS=OFF \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g"
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan -j"$jobs" --output-on-failure
