#!/bin/bash
# A run stopped at 1.6 s and resumed from its restart file to 2.4 s against one run straight to
# 2.4 s (lattice, dx = 0.04 m): every value of every row within 1e-9 of the straight run's
# (relative, or absolute for values below 1). The fluid alone and the Simbody body alone continue
# bit for bit; with the flap coupled the two runs part in the last bits.
# usage: check_restart.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
rm -rf "$folder" && mkdir -p "$folder"
common=(--resolution 3 --initial lattice --threads 2)
"$program" "${common[@]}" --end-time 1.6 --restart-interval 0.4 --output "$folder/resumed" > "$folder/first.log"
"$program" "${common[@]}" --end-time 2.4 --resume --output "$folder/resumed" > "$folder/resumed.log"
"$program" "${common[@]}" --end-time 2.4 --output "$folder/straight" > "$folder/straight.log"
a="$folder/resumed/test_2d_owsc_lattice.csv" b="$folder/straight/test_2d_owsc_lattice.csv"
[ "$(wc -l < "$a")" = "$(wc -l < "$b")" ] || { echo "FAIL: the resumed CSV has $(wc -l < "$a") lines, the straight one $(wc -l < "$b")"; exit 1; }
paste -d'|' "$a" "$b" | awk -F'|' 'NR > 1 {
    n = split($1, x, ","); split($2, y, ",");
    for (c = 1; c <= n; ++c) {
        d = x[c] - y[c]; if (d < 0) d = -d; s = (y[c] < 0 ? -y[c] : y[c]); if (s < 1) s = 1;
        if (d > 1e-9 * s) { printf "FAIL: row %d column %d: resumed %s, straight %s\n", NR, c, x[c], y[c]; bad = 1; exit 1 }
    }
} END { if (!bad) print "resumed run matches the straight run (" NR - 1 " rows)" }'
