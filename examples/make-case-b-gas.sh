#!/bin/sh
# Writes the gas table of reference case B (MODEL.md §6) to standard output:
#     sh make-case-b-gas.sh > case-b-gas.csv
#
# The ideal compressor cycle of a piston with stroke s = 2 r = 20 mm
# (r = 10 mm, l = 40 mm, no offset), between suction p_s = 1 bar and
# discharge p_d = 10 bar, with polytropic compression and re-expansion
# (exponent n = 1.1) and a clearance volume V_c = 0.03 V_swept.
#
# The cylinder volume at travel x from TDC is V = V_c + A x; the piston
# area A cancels from every ratio, so in units of the swept volume
#     V / V_swept = 0.03 + x / s.
# Column 2, moving towards TDC (compression, then discharge):
#     p = p_s (V_bdc / V)^n, capped at p_d.
# Column 3, moving away from TDC (re-expansion, then suction):
#     p = p_d (V_c / V)^n, floored at p_s.
# 201 rows, every 0.1 mm from 0 to the stroke.
set -eu
LC_ALL=C awk -v rows=200 -v stroke_mm=20 -v clearance=0.03 -v n=1.1 \
    -v p_s=1 -v p_d=10 'BEGIN {
    print "# Reference case B gas table, written by make-case-b-gas.sh: ideal"
    print "# compressor cycle, 1 bar suction, 10 bar discharge, polytropic n = 1.1,"
    print "# 3 % clearance volume, stroke 20 mm.  Pressures are absolute."
    print "travel [mm], p_compression [bar], p_expansion [bar]"
    v_bdc = clearance + 1
    for (i = 0; i <= rows; i++) {
        x = stroke_mm * i / rows
        v = clearance + x / stroke_mm
        pc = p_s * exp(n * log(v_bdc / v))
        if (pc > p_d) pc = p_d
        pe = p_d * exp(n * log(clearance / v))
        if (pe < p_s) pe = p_s
        printf "%.1f, %.9g, %.9g\n", x, pc, pe
    }
}'
