#!/bin/bash
# Body-fitted particles and the wave calibration as caches (lattice dx = 0.04 m, 20 relaxation
# steps, to keep it short):
#  - a fitted run that made its particles writes a restart, and the run resumes from it;
#  - a run with other fitting settings (more relaxation steps) remakes them, not reuses them;
#  - a valid particle file with half the particles is refused, naming --regenerate;
#  - a wave calibration whose gain was edited to 1e-9 is refused, naming --regenerate.
# usage: check_fitted_particles.sh PROGRAM FOLDER
set -eu
program=$1 folder=$2
rm -rf "$folder" && mkdir -p "$folder"
common=(--resolution 3 --stroke biesel --initial fitted --threads 2 --output "$folder/run")
fail() { echo "FAIL: $*"; exit 1; }
"$program" "${common[@]}" --relax-steps 20 --end-time 1.2 --restart-interval 0.4 > "$folder/made.log"
grep -q "body-fitted particles: 20 relaxation steps" "$folder/made.log" || fail "the first run did not make its particles"
"$program" "${common[@]}" --relax-steps 20 --end-time 1.6 --resume > "$folder/resumed.log" 2>&1 ||
    fail "the fitted run that made its particles does not resume (see $folder/resumed.log)"
grep -q "resumed from .* at t = 1.2 s" "$folder/resumed.log" || fail "the fitted run did not say it resumed at 1.2 s"
grep -q "body-fitted particles:" "$folder/resumed.log" && fail "the resumed run made the particles again"

"$program" "${common[@]}" --relax-steps 25 --end-time 1.1 > "$folder/other.log"
grep -q "body-fitted particles: 25 relaxation steps" "$folder/other.log" ||
    fail "a run with --relax-steps 25 reused the particles of 20 steps"

water=$(ls "$folder"/run/fitted_particles_dx*/Water.reload)
# A valid reload file (format 2) with the first half of the particles only.
python3 - "$water" <<'PYTHON'
import struct, sys
path = sys.argv[1]
data = open(path, "rb").read()
version, dim, n = struct.unpack_from("<IIQ", data, 14)
assert version == 2, version
name_length = struct.unpack_from("<I", data, 30)[0]
header = 34 + name_length + 8 * (1 + 2 * dim)
positions, volumes = data[header:header + 8 * n * dim], data[header + 8 * n * dim:]
half = n // 2
out = data[:22] + struct.pack("<Q", half) + data[30:header] + positions[:8 * half * dim] + volumes[:8 * half]
open(path, "wb").write(out)
PYTHON
set +e
"$program" "${common[@]}" --relax-steps 25 --end-time 1.1 > "$folder/half.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "Water.reload' (body-fitted particles of Water) holds [0-9]* particles, the body's lattice [0-9]*: it was changed or made otherwise; run with --regenerate" "$folder/half.log" ||
    fail "a Water.reload with half its particles was not refused (rc $status, see $folder/half.log)"

calibration=(--resolution 3 --initial lattice --threads 2 --output "$folder/calibration" --end-time 1.1)
mkdir -p "$folder/calibration"
python3 - "$folder/calibration/wave_calibration_dx0.040000.txt" <<'PYTHON'
import math, sys
key = {"c0": 10 * math.sqrt(9.81 * 0.691), "dx": 0.12 / 3, "kernel_correction": 0.0, "period": 2.0, "settle": 1.0,
       "smoothing_ratio": 1.3, "wave_height": 0.2}
with open(sys.argv[1], "w") as out:
    for name in sorted(key):
        out.write(f"{name} {key[name]!r}\n")
    out.write("stroke_gain 1e-9\n")
PYTHON
set +e
"$program" "${calibration[@]}" --stroke calibrated > "$folder/calibration.log" 2>&1
status=$?
set -e
[ $status = 2 ] && grep -q "holds no stroke gain in \[0.333333, 3.000000\] (edited or corrupt): delete it, or run with --regenerate" "$folder/calibration.log" ||
    fail "an edited calibration gain was not refused (rc $status, see $folder/calibration.log)"
echo "a fitted run resumes, other fitting settings remake the particles, a cut particle file and an edited calibration are refused"
