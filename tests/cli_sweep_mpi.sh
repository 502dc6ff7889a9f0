#!/usr/bin/env bash
# crankfilm sweep under MPI (docs/sweep.md, "On a cluster"): a small sweep
# with two ranks on this machine writes the same sweep.csv as the serial
# run (same rows, the same numbers: each case is computed the same way),
# invalid and complete cases alike, and a rerun under MPI skips what is
# complete.  Registered only in an MPI build (tests/CMakeLists.txt).  CTest
# sets CRANKFILM_BIN, CRANKFILM_SOURCE_DIR and MPIEXEC.
set -uo pipefail

bin=${CRANKFILM_BIN:?CRANKFILM_BIN is not set}
src=${CRANKFILM_SOURCE_DIR:?CRANKFILM_SOURCE_DIR is not set}
mpiexec=${MPIEXEC:-mpirun}
[ -n "$mpiexec" ] || mpiexec=mpirun

failures=0
checks=0
fail() { echo "cli_sweep_mpi.sh: FAIL: $*" >&2; failures=$((failures + 1)); }
check() {
  local what=$1; shift
  checks=$((checks + 1))
  if ! "$@"; then fail "$what"; fi
}
if ! command -v "$mpiexec" >/dev/null 2>&1; then
  echo "cli_sweep_mpi.sh: $mpiexec is missing (Debian: openmpi-bin; scripts/install-deps.sh)" >&2
  exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/crankfilm-sweep-mpi.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# Under AddressSanitizer OpenMPI's own allocations that live until exit
# are reported as leaks: suppressed, in OpenMPI's libraries only.
export LSAN_OPTIONS="suppressions=$src/tests/lsan-mpi.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# Two ranks on a machine that may have fewer cores; as root in CI.
mpirun_=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)

case_ini=$tmp/case.ini
sed -e 's/^revolutions = .*/revolutions = 1/' -e 's/^until = .*/revolutions = 1/' \
    -e '/^max_revolutions/d' -e '/^steady_tolerance/d' -e 's/^fields = yes/fields = no/' \
    -e '/^snapshots/d' -e '/^grid = /d' -e 's/^model = fvm/model = short/' \
    "$src/examples/case-a.ini" >"$case_ini"
# 3 x 2 = 6 cases, two of them invalid (viscosity 0).
vary=(--vary bearing.viscosity=0,0.1Pa.s,0.4Pa.s --vary bearing.clearance=0.3mm,0.5mm)

"$bin" sweep "$case_ini" "${vary[@]}" -o "$tmp/serial" -j 2 >"$tmp/serial.out" 2>"$tmp/serial.err"; rc_serial=$?
"${mpirun_[@]}" "$bin" sweep "$case_ini" "${vary[@]}" -o "$tmp/mpi" >"$tmp/mpi.out" 2>"$tmp/mpi.err"; rc_mpi=$?
check "serial: exit 1, two cases are invalid (got $rc_serial)" test "$rc_serial" -eq 1
check "mpi: exit 1 too (got $rc_mpi)" test "$rc_mpi" -ne 0
check "mpi: ran on 2 ranks" grep -q "on 2 ranks" "$tmp/mpi.out"
check "mpi: one summary line (rank 0's)" test "$(grep -c '^sweep: 6 cases' "$tmp/mpi.out")" -eq 1
check "serial table: 6 rows" test "$(tail -n +2 "$tmp/serial/sweep.csv" | grep -c .)" -eq 6
check "the same sweep.csv under MPI as serially" cmp "$tmp/serial/sweep.csv" "$tmp/mpi/sweep.csv"
check "4 completed" test "$(grep -c ',completed,' "$tmp/mpi/sweep.csv")" -eq 4
check "2 invalid, with their reason" test "$(grep -c '^[12],0,.*,invalid,.*expected a positive dynamic viscosity' "$tmp/mpi/sweep.csv")" -eq 2
for k in 3 4 5 6; do
  check "case $k has its run folder" test -s "$tmp/mpi/cases/000$k/summary.json"
done
check "mpi: the maps" test -s "$tmp/mpi/plots/h_min_map.png"

# A rerun under MPI skips the complete cases, counted over both ranks.
"${mpirun_[@]}" "$bin" sweep "$case_ini" "${vary[@]}" -o "$tmp/mpi" >"$tmp/rerun.out" 2>"$tmp/rerun.err"
check "mpi rerun: 4 skipped" grep -q "(4 skipped, already complete)" "$tmp/rerun.out"
check "mpi rerun: the same table" cmp "$tmp/serial/sweep.csv" "$tmp/mpi/sweep.csv"

# A plain run is unaffected by the MPI build (no launcher needed).
"$bin" -q run "$case_ini" -o "$tmp/run"; rc=$?
check "crankfilm run without mpirun: exit 0 (got $rc)" test "$rc" -eq 0

echo "cli_sweep_mpi.sh: $checks checks, $failures failed"
if [ "$failures" -ne 0 ]; then
  for f in serial.err mpi.err rerun.err; do echo "--- $f"; cat "$tmp/$f"; done >&2
fi
[ "$failures" -eq 0 ]
