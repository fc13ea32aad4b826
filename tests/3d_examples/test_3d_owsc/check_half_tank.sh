#!/bin/bash
# The half tank (--half-tank), as CI's smoke run has the whole one (dx = 0.06 m, lattice, 0.1 s
# settling, 0.2 s of the piston): it passes --check; stopped at 0.2 s and resumed to 0.3 s it
# equals the straight run byte for byte (the restart carries the body of the water's image,
# which the resumed run chooses again); and its restart is refused to a run of the whole tank,
# naming the setting.
# usage: check_half_tank.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
rm -rf "$folder" && mkdir -p "$folder"
whole=(--resolution 2 --allow-thin-flap --initial lattice --settle 0.1 --sample 0.05 --threads 2)
half=("${whole[@]}" --half-tank)
"$program" "${half[@]}" --end-time 0.3 --check --output "$folder/straight" > "$folder/straight.log"
"$program" "${half[@]}" --end-time 0.2 --restart-interval 0.1 --output "$folder/resumed" > "$folder/first.log"
"$program" "${half[@]}" --end-time 0.3 --resume --output "$folder/resumed" > "$folder/resumed.log"
grep -q "resumed from .* at t = 0.2 s" "$folder/resumed.log" ||
    { echo "FAIL: the resumed run did not resume at 0.2 s (see $folder/resumed.log)"; exit 1; }
a="$folder/resumed/test_3d_owsc_lattice.csv" b="$folder/straight/test_3d_owsc_lattice.csv"
if ! cmp -s "$a" "$b"; then
    line=$(cmp "$a" "$b" | sed 's/.* line //')
    echo "FAIL: line $line of the CSV differs:"
    echo "  resumed  $(sed -n "${line}p" "$a")"
    echo "  straight $(sed -n "${line}p" "$b")"
    exit 1
fi
echo "the half tank resumed equals the straight run byte for byte ($(($(wc -l < "$b") - 1)) rows)"
"$program" "${half[@]}" --end-time 0.2 --restart-interval 0.1 --output "$folder/again" > "$folder/again.log"
set +e
"$program" "${whole[@]}" --end-time 0.3 --resume --output "$folder/again" > "$folder/whole.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "its half_tank is true, this run's false" "$folder/whole.log" ||
    { echo "FAIL: the whole tank resumed from the half tank's restart (rc $status, see $folder/whole.log)"; exit 1; }
echo "the whole tank refuses the half tank's restart: $(grep -o 'error: .*' "$folder/whole.log" | head -1)"
