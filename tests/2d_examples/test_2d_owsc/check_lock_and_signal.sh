#!/bin/bash
# A case run on an output folder another run holds is refused (the lock held here by flock(1),
# as a running case holds it); a run sent SIGINT stops between two steps with a message and exit
# status 130, its CSV of whole rows and no temporary file left.
# usage: check_lock_and_signal.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
rm -rf "$folder" && mkdir -p "$folder/busy" "$folder/interrupted"
common=(--resolution 3 --stroke biesel --initial lattice --threads 2)
fail() { echo "FAIL: $*"; exit 1; }
set +e
flock --nonblock "$folder/busy" "$program" "${common[@]}" --end-time 1.1 --output "$folder/busy" > "$folder/busy.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "output folder '$folder/busy' is in use by another bodyfit run" "$folder/busy.log" ||
    fail "a run on a locked output folder was not refused (rc $status, see $folder/busy.log)"

"$program" "${common[@]}" --end-time 5 --restart-interval 0.2 --output "$folder/interrupted" > "$folder/interrupted.log" 2>&1 &
pid=$!
csv="$folder/interrupted/test_2d_owsc_lattice.csv"
for _ in $(seq 1 600); do # until the run has written some rows (at most a minute)
    [ -f "$csv" ] && [ "$(wc -l < "$csv")" -gt 5 ] && break
    sleep 0.1
done
kill -INT $pid
set +e
wait $pid
status=$?
set -e
[ $status = 130 ] || fail "the interrupted run exited $status, not 130 (see $folder/interrupted.log)"
grep -q "interrupted: SIGINT received; the run stopped at t = .* s, between two steps, every file it wrote whole" "$folder/interrupted.log" ||
    fail "the interrupted run did not say so (see $folder/interrupted.log)"
columns=$(head -1 "$csv" | tr ',' '\n' | wc -l)
awk -F, -v n="$columns" 'NF != n { exit 1 }' "$csv" || fail "the CSV of the interrupted run has a torn row"
[ -z "$(tail -c 1 "$csv")" ] || fail "the CSV of the interrupted run does not end with a whole line"
leftover=$(find "$folder/interrupted" -name "*.tmp*" | head -1)
[ -z "$leftover" ] || fail "the interrupted run left $leftover"
echo "a locked folder is refused; SIGINT ends the run with status 130, $(($(wc -l < "$csv") - 1)) whole rows and no temporary file"
