#!/bin/bash
# A run stopped at 1.6 s and resumed from its restart file to 2.4 s against one run straight to
# 2.4 s (lattice, dx = 0.04 m, the flap released at 1 s): the two CSV files must be the same byte
# for byte, the rows after 1.6 s that the resumed run computed included. The restart file holds
# all the run carries from step to step, the flap's Simbody state with its previous step among
# it, so the resumed run takes the same steps on the same doubles as the straight one.
# Then, from the same restart file: a resume with another wave is refused naming the setting; a
# resume whose CSV was deleted rewrites it whole from the restart's own record; a restart file with
# one bit changed is refused.
# usage: check_restart.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
resume_time=1.6
rm -rf "$folder" && mkdir -p "$folder"
common=(--resolution 3 --initial lattice --stroke biesel --threads 2)
"$program" "${common[@]}" --end-time $resume_time --restart-interval 0.4 --output "$folder/resumed" > "$folder/first.log"
"$program" "${common[@]}" --end-time 2.4 --resume --output "$folder/resumed" > "$folder/resumed.log"
"$program" "${common[@]}" --end-time 2.4 --output "$folder/straight" > "$folder/straight.log"
# A resumed run that started again from 0 would match too: it must say where it resumed.
grep -q "resumed from .* at t = $resume_time s" "$folder/resumed.log" ||
    { echo "FAIL: the resumed run did not resume at $resume_time s (see $folder/resumed.log)"; exit 1; }
a="$folder/resumed/test_2d_owsc_lattice.csv" b="$folder/straight/test_2d_owsc_lattice.csv"
rows=$(($(wc -l < "$b") - 1))
after=$(awk -F, -v t=$resume_time 'NR > 1 && $1 > t + 1e-9' "$b" | wc -l)
[ "$(wc -l < "$a")" = "$(wc -l < "$b")" ] || { echo "FAIL: the resumed CSV has $(wc -l < "$a") lines, the straight one $(wc -l < "$b")"; exit 1; }
[ "$after" -gt 0 ] || { echo "FAIL: the straight CSV has no rows after $resume_time s"; exit 1; }
if ! cmp -s "$a" "$b"; then
    line=$(cmp "$a" "$b" | sed 's/.* line //')
    echo "FAIL: line $line of the CSV differs:"
    echo "  resumed  $(sed -n "${line}p" "$a")"
    echo "  straight $(sed -n "${line}p" "$b")"
    exit 1
fi
echo "resumed run equals the straight run byte for byte ($rows rows, $after of them after the resume at $resume_time s)"

# Keep the 1.6 s restart: the straight run's setup writes no restart, the resumed one's last is at 2.4 s.
"$program" "${common[@]}" --end-time $resume_time --restart-interval 0.4 --output "$folder/again" > "$folder/again.log"
restart="$folder/again/test_2d_owsc_lattice.restart"
set +e
"$program" "${common[@]}" --end-time 2.4 --resume --wave-height 0.15 --output "$folder/again" > "$folder/changed.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "belongs to another run: its wave_height is 0.2, this run's 0.15" "$folder/changed.log" ||
    { echo "FAIL: a resume with another --wave-height was not refused (rc $status, see $folder/changed.log)"; exit 1; }
cp "$restart" "$folder/kept.restart"
rm "$folder/again/test_2d_owsc_lattice.csv"
"$program" "${common[@]}" --end-time 2.4 --resume --output "$folder/again" > "$folder/no_csv.log"
cmp -s "$folder/again/test_2d_owsc_lattice.csv" "$b" ||
    { echo "FAIL: a resume without its CSV did not write the whole record (see $folder/again)"; exit 1; }
size=$(stat -c %s "$folder/kept.restart")
printf '\x7f' | dd of="$folder/kept.restart" bs=1 seek=$((size / 2)) conv=notrunc status=none
cp "$folder/kept.restart" "$restart"
set +e
"$program" "${common[@]}" --end-time 2.4 --resume --output "$folder/again" > "$folder/flipped.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "its hash does not match" "$folder/flipped.log" ||
    { echo "FAIL: a changed restart file was not refused (rc $status, see $folder/flipped.log)"; exit 1; }
echo "a resume with another wave, and one from a changed restart file, are refused; one without its CSV rewrites it whole"
