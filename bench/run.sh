#!/usr/bin/env bash
# Builds the benchmarks in Release (build-bench/) and runs them, printing
# the machine they ran on so that results can be recorded in bench/README.md.
#   bench/run.sh [bench_ideal options, e.g. --revolutions 500 --repeats 5]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
cmake --build build-bench -j2 --target bench_ideal >/dev/null

echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "cpu:     $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)"
echo "cores:   $(nproc)"
echo "commit:  $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "cc:      $(cc --version | head -n 1)"
echo
build-bench/bench/bench_ideal "$@"
