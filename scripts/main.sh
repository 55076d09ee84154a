#!/usr/bin/env bash
# Builds ktc (installing dependencies if missing) and runs the main job: a chi(E,b) table for
# Lucy's potential. Extra arguments go to ktc-scatter.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ktc-scatter >/dev/null
exec build/apps/ktc-scatter "$@"
