#!/usr/bin/env bash
# Sweep throughput (bench/README.md, "sweep"): cases per minute of
# `crankfilm sweep` on 1 and 2 cores (-j 1, -j 2) for a sweep of reference
# case A (examples/case-a.ini as it is: hybrid, until = steady, fields)
# over the pin's clearance, with the short-bearing film and with the
# finite-length fvm film (--vary film.model=short or fvm, one value).
#
#   bench/bench_sweep.sh [--cases-short N] [--cases-fvm N] [--jobs "1 2"] [--repeats K]
#
# Builds crankfilm in Release in build-bench-sweep/ (or uses $CRANKFILM_BIN),
# prints the machine, then one row per film and -j: the cases, the sweep's
# own rate (cases run / wall time of the running, as the sweep prints it)
# and the whole command's (with loading, the table and the plots), the
# best of K repeats (default 3: the machine may be busy with other work),
# and the mean revolutions a case ran to its steady state.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

cases_short=16
cases_fvm=8   # each at least 2: a range of N values
jobs_list="1 2"
repeats=3
while [ $# -gt 0 ]; do
  case $1 in
    --cases-short) cases_short=$2; shift 2 ;;
    --cases-fvm) cases_fvm=$2; shift 2 ;;
    --jobs) jobs_list=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    *) echo "bench_sweep.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

bin=${CRANKFILM_BIN:-}
if [ -z "$bin" ]; then
  cmake -S . -B build-bench-sweep -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
  cmake --build build-bench-sweep -j2 --target crankfilm_cli >/dev/null
  bin=build-bench-sweep/crankfilm
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/crankfilm-bench-sweep.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "cpu:     $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)"
echo "cores:   $(nproc)"
echo "commit:  $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "cc:      $(cc --version | head -n 1)"
echo "case:    examples/case-a.ini as it is, --vary film.model=FILM --vary bearing.clearance=0.3mm..0.6mm:N"
echo
printf '| %-6s | %5s | %2s | %8s | %16s | %18s | %12s |\n' film cases j "revs/case" "sweep cases/min" \
    "command cases/min" "s per case"
printf '|%s|%s|%s|%s|%s|%s|%s|\n' "--------" "------:" "---:" "----------:" "-----------------:" \
    "-------------------:" "-------------:"
for film in short fvm; do
  n=$cases_short
  [ "$film" = fvm ] && n=$cases_fvm
  for j in $jobs_list; do
    best_rate=0
    best_wall=1e30
    for _ in $(seq 1 "$repeats"); do
      out=$tmp/$film-$j
      rm -rf "$out"
      t0=$(date +%s.%N)
      "$bin" sweep examples/case-a.ini --vary "film.model=$film" --vary "bearing.clearance=0.3mm..0.6mm:$n" \
          -o "$out" -j "$j" \
          >"$tmp/out.txt" 2>"$tmp/err.txt" || { cat "$tmp/err.txt" >&2; exit 1; }
      t1=$(date +%s.%N)
      rate=$(sed -n 's/.*cases run in .* s (\([0-9.e+]*\) cases per minute).*/\1/p' "$tmp/out.txt")
      best_rate=$(awk -v a="$best_rate" -v b="$rate" 'BEGIN { print (b > a ? b : a) }')
      best_wall=$(awk -v a="$best_wall" -v b="$(awk -v t0="$t0" -v t1="$t1" 'BEGIN { print t1 - t0 }')" \
                  'BEGIN { print (b < a ? b : a) }')
    done
    c=$(head -n 1 "$out/sweep.csv" | tr ',' '\n' | grep -nx 'revolutions \[1\]' | cut -d: -f1)
    revs=$(awk -F, -v c="$c" 'NR > 1 { s += $c; n++ } END { print (n ? s / n : 0) }' "$out/sweep.csv")
    awk -v film="$film" -v n="$n" -v j="$j" -v revs="$revs" -v rate="$best_rate" -v w="$best_wall" 'BEGIN {
        printf "| %-6s | %5d | %2d | %8.2f | %16.1f | %18.1f | %12.3f |\n", film, n, j, revs, rate, 60 * n / w,
               60 / rate }'
  done
done
