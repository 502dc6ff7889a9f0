#!/usr/bin/env bash
# Builds the benchmarks in Release (build-bench/) and runs them, printing
# the machine they ran on so that results can be recorded in bench/README.md.
#   bench/run.sh                     every benchmark with its defaults
#   bench/run.sh NAME [options]      one of: ideal film bearing joint,
#                                    with that program's options
#                                    (e.g. bench/run.sh ideal --revolutions 500)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

all=(ideal film bearing joint)
which=("${all[@]}")
if [ $# -gt 0 ]; then
  case " ${all[*]} " in
    *" $1 "*) which=("$1"); shift ;;
    *) echo "bench/run.sh: unknown benchmark '$1' (one of: ${all[*]})" >&2; exit 2 ;;
  esac
fi

cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
for name in "${which[@]}"; do
  cmake --build build-bench -j2 --target "bench_$name" >/dev/null
done

echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "cpu:     $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)"
echo "cores:   $(nproc)"
echo "commit:  $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "cc:      $(cc --version | head -n 1)"
for name in "${which[@]}"; do
  echo
  echo "== bench_$name"
  "build-bench/bench/bench_$name" "$@"
done
