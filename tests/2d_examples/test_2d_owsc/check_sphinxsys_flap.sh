#!/bin/bash
# The 2-D OWSC with SPHinXsys's flap model (centre of mass and inertia at the hinge, a linear
# damper of 20 N m s per metre of the 1.04 m width) at its spacing (dx = 0.03 m), lattice, Biesel's
# stroke, 13 s: the flap must swing as SPHinXsys's own test_2d_owsc does on this machine
# (../shared/reference: amplitude 24.36 deg, shoreward pitch lagging WP04 by 45.5 deg, over the
# waves' last periods), within 10 % in amplitude and 15 deg in phase.
# usage: check_sphinxsys_flap.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
rm -rf "$folder" && mkdir -p "$folder"
"$program" --resolution 4 --initial lattice --stroke biesel --centre-of-mass hinge --inertia-about hinge \
    --pto-damping 20.8 --threads 2 --output "$folder" > "$folder/run.log"
line=$(grep "lattice: .*flap amplitude" "$folder/run.log") || { echo "FAIL: no flap figures (see $folder/run.log)"; exit 1; }
amplitude=$(sed 's/.*flap amplitude \([-0-9.e+]*\) deg.*/\1/' <<<"$line")
phase=$(sed 's/.*phase behind WP04 \([-0-9.e+]*\) deg.*/\1/' <<<"$line")
# Our angle is anticlockwise, x running shoreward: shoreward pitch is minus the angle, half a
# period away.
python3 - "$amplitude" "$phase" <<'PYTHON'
import math, sys
amplitude, phase = float(sys.argv[1]), float(sys.argv[2])
pitch_lag = math.remainder(phase + 180.0, 360.0)
ok = abs(amplitude / 24.36 - 1.0) <= 0.10 and abs(pitch_lag - 45.5) <= 15.0
print(f"flap amplitude {amplitude:.2f} deg (SPHinXsys 24.36, bound 10 %), shoreward pitch behind WP04 "
      f"{pitch_lag:.1f} deg (SPHinXsys 45.5, bound 15 deg): {'pass' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PYTHON
