#!/usr/bin/env bash
# The bodyfit command on the sphere asset: a short run and its files, summary.json, --dry-run,
# --scale/--translate, progress output, and every kind of bad input (exit 2 and a message naming
# the problem, no crash, no hang, no partial files).
# Usage: check_cli.sh BODYFIT_PROGRAM SPHERE_STL WORK_DIR
set -u
program=$(readlink -f "$1") mesh=$(readlink -f "$2") work=$(readlink -m "$3")
rm -rf "$work" && mkdir -p "$work"
failures=0 checks=0

pass() { checks=$((checks + 1)); echo "ok:   $*"; }
fail() { checks=$((checks + 1)); failures=$((failures + 1)); echo "FAIL: $*"; }
check() { # check DESCRIPTION COMMAND...: passes when the command succeeds
    local what=$1
    shift
    if "$@"; then pass "$what"; else fail "$what"; fi
}

# run NAME ARGS...: runs the program in its own empty folder $work/NAME; status in $status,
# stdout in $work/NAME.out, stderr in $work/NAME.err.
run() {
    local name=$1
    shift
    mkdir -p "$work/$name"
    (cd "$work/$name" && timeout 60 "$program" "$@" >"$work/$name.out" 2>"$work/$name.err")
    status=$?
}

# A crude but strict-enough JSON check without python: strings removed, only JSON tokens left,
# brackets balanced, no trailing commas, no NaN/Infinity. python3's parser too when there is one.
json_ok() {
    local file=$1 stripped
    stripped=$(sed -E 's/"([^"\\]|\\.)*"/S/g' "$file" | tr -d ' \n\t\r')
    stripped=$(sed -E 's/true|false|null/0/g' <<<"$stripped")
    [[ $stripped == \{*\} ]] || { echo "  not an object"; return 1; }
    if grep -q '[^][{}:,S0-9eE.+-]' <<<"$stripped"; then echo "  stray characters"; return 1; fi
    if grep -qE ',[]}]|[[{],|::|,,' <<<"$stripped"; then echo "  misplaced comma or colon"; return 1; fi
    local open close
    open=$(tr -cd '{' <<<"$stripped" | wc -c) close=$(tr -cd '}' <<<"$stripped" | wc -c)
    [ "$open" -eq "$close" ] || { echo "  unbalanced braces"; return 1; }
    open=$(tr -cd '[' <<<"$stripped" | wc -c) close=$(tr -cd ']' <<<"$stripped" | wc -c)
    [ "$open" -eq "$close" ] || { echo "  unbalanced brackets"; return 1; }
    if command -v python3 >/dev/null; then
        python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$file" || return 1
    fi
    return 0
}

# expect_error WORD ARGS...: exit status 2, "bodyfit: error:" and WORD (case-insensitive) on stderr.
expect_error() {
    local word=$1
    shift
    run bad "$@"
    local message
    message=$(grep "bodyfit: error:" "$work/bad.err" | head -1)
    if [ $status -eq 2 ] && grep -qiF -- "$word" <<<"$message"; then
        pass "$* -> 2: ${message:0:150}"
    else
        fail "$* -> exit $status, expected 2 and a message with '$word'; stderr:"
        tail -3 "$work/bad.err"
    fi
}

# --- help and version ------------------------------------------------------------------------
run help --help
check "--help exits 0 and lists the exit statuses" \
    bash -c "[ $status -eq 0 ] && grep -q 'Exit status' '$work/help.out' && grep -q 'internal error' '$work/help.out'"
run generate_help generate --help
check "generate --help exits 0 and lists the options" \
    bash -c "[ $status -eq 0 ] && grep -q -- '--refinement' '$work/generate_help.out' && grep -q -- '--dry-run' '$work/generate_help.out'"
run version --version
check "--version exits 0 and names the version" \
    bash -c "[ $status -eq 0 ] && grep -qE '^bodyfit [0-9]+\.[0-9]+' '$work/version.out'"

# --- a short run: dx = 8 in a sphere of radius 40 (about 520 particles), every format ------------
run full generate "$mesh" --dx 8 --steps 20 --format vtp,csv,reload,ply,h5part --out out
out="$work/full/out"
check "run exits 0" [ $status -eq 0 ]
for file in particles.vtp particles.csv particles.reload particles.ply particles.h5part history.csv summary.json; do
    check "run wrote $file" test -s "$out/$file"
done
check "no temporary file is left" bash -c "! ls '$out' | grep -q tmp"
count=$(sed -nE 's/^  "particles": ([0-9]+),?$/\1/p' "$out/summary.json")
check "summary.json has the particle count ($count)" bash -c "[ -n '$count' ] && [ '$count' -ge 450 ] && [ '$count' -le 650 ]"
check "summary.json parses" json_ok "$out/summary.json"
check "summary.json has the final diagnostics" grep -q '"residual_interior"' "$out/summary.json"
check "summary.json has the timings" grep -q '"level_set"' "$out/summary.json"
check "summary.json says 20 steps ran" grep -q '"steps_run": 20,' "$out/summary.json"
check "particles.csv has a header and one row per particle" \
    bash -c "[ \$(wc -l <'$out/particles.csv') -eq $((count + 1)) ] && head -1 '$out/particles.csv' | grep -q '^x,y,z,volume'"
# header 30, identity (version 2): name length 4 + "sphere_R40" 10 + dx and the domain's corners 56.
check "particles.reload has its exact size" [ "$(stat -c %s "$out/particles.reload")" -eq $((100 + count * 32)) ]
check "particles.reload is format version 2 and names its body" \
    bash -c "[ \"\$(od -An -tu4 -j14 -N4 '$out/particles.reload' | tr -d ' ')\" = 2 ] && head -c 100 '$out/particles.reload' | grep -aq sphere_R40"
check "particles.ply has a PLY header for the particles" \
    bash -c "head -c 300 '$out/particles.ply' | grep -aq 'element vertex $count' && head -c 40 '$out/particles.ply' | grep -aq 'binary_little_endian 1.0'"
# particles.h5part read by h5py (Debian's python3-h5py, which bodyfit.sh installs; the pyenv python3
# first in PATH lacks it): the H5Part layout, one value per particle, the CSV's values exactly (the
# CSV's 17 significant digits round-trip).
h5part_matches_csv() {
    /usr/bin/python3 - "$out/particles.h5part" "$out/particles.csv" "$count" <<'EOF_PY'
import sys
import h5py
import numpy as np

h5_path, csv_path, count = sys.argv[1], sys.argv[2], int(sys.argv[3])
with h5py.File(h5_path, "r") as f:
    if list(f.keys()) != ["Step#0"]:
        sys.exit("  groups %s, expected ['Step#0']" % list(f.keys()))
    step = f["Step#0"]
    if float(step.attrs["TimeValue"]) != 0.0:
        sys.exit("  TimeValue %r, expected 0" % step.attrs["TimeValue"])
    names = list(step.keys())
    columns = {name: step[name][:] for name in names}
header = open(csv_path).readline().strip().split(",")
table = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
expected = ["Volume" if name == "volume" else name for name in header]
if sorted(names) != sorted(expected):
    sys.exit("  datasets %s, CSV columns %s" % (names, header))
for k, name in enumerate(expected):
    values = columns[name]
    if values.shape != (count,) or values.dtype != np.float64:
        sys.exit("  %s: shape %s dtype %s, expected (%d,) float64" % (name, values.shape, values.dtype, count))
    if not np.array_equal(values, table[:, k]):
        sys.exit("  %s differs from the CSV by up to %g" % (name, np.max(np.abs(values - table[:, k]))))
print("  %d datasets of %d values equal the CSV's" % (len(names), count))
EOF_PY
}
if /usr/bin/python3 -c "import h5py, numpy" 2>/dev/null; then
    pass "h5py and numpy import in /usr/bin/python3"
    check "particles.h5part read by h5py: $count particles, the CSV's values" h5part_matches_csv
else
    fail "h5py and numpy do not import in /usr/bin/python3 (install python3-h5py and python3-numpy, as bodyfit.sh does); particles.h5part unchecked"
fi
check "history.csv has rows at step 0 and step 20" \
    bash -c "grep -q '^0,' '$out/history.csv' && grep -q '^20,' '$out/history.csv'"
check "the summary on stdout has counts, timings and diagnostics" \
    bash -c "grep -q 'particles  ' '$work/full.out' && grep -q 'level set \[s\]' '$work/full.out' && grep -q 'D_avg' '$work/full.out' && grep -q 'spacing min' '$work/full.out'"
check "progress (stderr not a terminal): ten plain lines, no carriage return" \
    bash -c "[ \$(grep -c 'bodyfit: step' '$work/full.err') -eq 10 ] && grep -q 'step 20/20' '$work/full.err' && ! grep -q $'\r' '$work/full.err'"
check "the stdout summary's particle count matches summary.json" \
    bash -c "grep -E '^  particles +$count\$' '$work/full.out' >/dev/null"

# Default formats, --quiet, and the same seed giving the same particles.
run quiet generate "$mesh" --dx 8 --steps 20 --format vtp,csv,reload,ply --quiet --threads 1
check "--quiet run exits 0 with nothing on stderr" bash -c "[ $status -eq 0 ] && [ ! -s '$work/quiet.err' ]"
check "the same seed with another thread count gives the same particles" \
    cmp -s "$out/particles.reload" "$work/quiet/bodyfit_output/particles.reload"
run defaults generate "$mesh" --dx 8 --steps 0 --quiet
check "default formats are vtp, csv and reload" bash -c "[ $status -eq 0 ] && cd '$work/defaults/bodyfit_output' && \
    [ -s particles.vtp ] && [ -s particles.csv ] && [ -s particles.reload ] && [ ! -e particles.ply ] && \
    [ ! -e particles.h5part ] && [ -s summary.json ]"
run tolerance generate "$mesh" --dx 8 --tolerance 0.05 --quiet --out t
check "--tolerance stops the run early" \
    bash -c "[ $status -eq 0 ] && grep -q '\"converged\": true' '$work/tolerance/t/summary.json'"

# --- dry run ---------------------------------------------------------------------------------
run dry generate "$mesh" --dx 8 --dry-run
check "--dry-run exits 0" [ $status -eq 0 ]
check "--dry-run prints the expected count (volume / dx^3 = 524)" grep -qE 'expected particles +52[0-9]' "$work/dry.out"
check "--dry-run prints triangles, bounding box, volume and memory" \
    bash -c "grep -q 'triangles  *81920' '$work/dry.out' && grep -q 'bounding box lower  *-40 -40 -40' '$work/dry.out' && \
    grep -q 'enclosed volume' '$work/dry.out' && grep -q 'estimated peak memory' '$work/dry.out'"
check "--dry-run writes no file at all" bash -c "[ -z \"\$(ls -A '$work/dry')\" ]"

# --scale 0.5 --translate 100,0,0: the sphere of radius 20 around (100, 0, 0).
check "--dry-run keeps level-set nodes at dx in the thick sphere" grep -qE 'level-set spacing +8 +\(dx / 1\)' "$work/dry.out"
run thin generate "$(dirname "$mesh")/stent_palmaz_schatz.stl" --dx 0.04 --dry-run
check "--dry-run halves the level-set spacing in a stent 3 dx thick" grep -qE 'level-set spacing +0.02 +\(dx / 2\)' "$work/thin.out"
run moved generate "$mesh" --dx 8 --scale 0.5 --translate 100,0,0 --dry-run
lower=$(sed -nE 's/^  bounding box lower +//p' "$work/moved.out")
upper=$(sed -nE 's/^  bounding box upper +//p' "$work/moved.out")
within() { awk -v a="$1" -v b="$2" 'BEGIN { exit !((a - b) ^ 2 < 1e-12) }'; }
box_moved() {
    read -r lx ly lz <<<"$lower"
    read -r ux uy uz <<<"$upper"
    within "$lx" 80 && within "$ly" -20 && within "$lz" -20 && within "$ux" 120 && within "$uy" 20 && within "$uz" 20
}
check "--scale 0.5 --translate 100,0,0 moves the box to [80,120] x [-20,20]^2 ($lower to $upper)" box_moved
check "--scale 0.5 divides the expected count by 8 (about 65)" grep -qE 'expected particles +6[0-9] ' "$work/moved.out"
run moved_separate generate "$mesh" --dx 8 --translate -100,0,0 --dry-run
check "--translate takes a negative first value as a separate argument" \
    grep -qE '^  bounding box lower +-140 -40 -40' "$work/moved_separate.out"

# --- lengths far from 1: the sphere's particles at any scale, or a refusal naming the problem ------
# (phi stored as a float in absolute units overflowed at 1e40 and the walk to the opposite wall
# never ended; at 1e-42 the missing-neighbour integral overflowed to a non-finite position).
for scaled in "1e40 8e40" "1e-42 8e-42"; do
    read -r scale scaled_dx <<<"$scaled"
    run "scale_$scale" generate "$mesh" --dx "$scaled_dx" --scale "$scale" --steps 20 --format reload --quiet --out o
    scaled_count=$(sed -nE 's/^  "particles": ([0-9]+),?$/\1/p' "$work/scale_$scale/o/summary.json" 2>/dev/null)
    check "--scale $scale --dx $scaled_dx exits 0 with the unscaled run's $count particles, none outside" \
        bash -c "[ $status -eq 0 ] && [ '$scaled_count' = '$count' ] && grep -q '\"particles_outside_mesh\": 0,' '$work/scale_$scale/o/summary.json'"
done
expect_error "dx from the origin" generate "$mesh" --dx 8 --translate 1e20,0,0
expect_error "--dx" generate "$mesh" --dx 1e-70 --scale 1e-69

# --tolerance on a plate 3 dx thick, which has no interior particle (phi < -2h): the interior
# residual of nothing once stopped it at step 0 as "converged" with particles outside the mesh.
brick_stl() { # brick_stl PATH HX HY HZ: an ASCII STL of the box [-HX,HX] x [-HY,HY] x [-HZ,HZ]
    awk -v hx="$2" -v hy="$3" -v hz="$4" 'BEGIN {
        split("0 1 3 2 4 6 7 5 0 4 5 1 2 3 7 6 0 2 6 4 1 5 7 3", q, " ")
        print "solid brick"
        for (f = 0; f < 6; ++f) for (t = 0; t < 2; ++t) {
            print "facet normal 0 0 0"; print "outer loop"
            split(t ? "1 3 4" : "1 2 3", c, " ")
            for (k = 1; k <= 3; ++k) {
                v = q[4 * f + c[k]]
                printf "vertex %g %g %g\n", (v >= 4 ? hx : -hx), (v % 4 >= 2 ? hy : -hy), (v % 2 ? hz : -hz)
            }
            print "endloop"; print "endfacet"
        }
        print "endsolid brick" }' >"$1"
}
brick_stl "$work/plate.stl" 20 20 1.5
expect_error "interior particles" generate "$work/plate.stl" --dx 1 --tolerance 0.05 --out plate
check "the refused --tolerance run wrote no particle file" bash -c "! find '$work/bad/plate' -name 'particles.*' 2>/dev/null | grep -q ."
run plate_steps generate "$work/plate.stl" --dx 1 --steps 5 --quiet --out o
check "the same plate with --steps 5 runs (exit $status)" bash -c "[ $status -eq 0 ] && grep -q '\"converged\": false' '$work/plate_steps/o/summary.json'"

# --- bad input -------------------------------------------------------------------------------
expect_error "subcommand" frobnicate
expect_error "subcommand"
expect_error "unrecognised option" generate "$mesh" --dx 8 --bogus
expect_error "MESH" generate --dx 8
expect_error "--dx" generate "$mesh"
expect_error "--dx" generate "$mesh" --dx 0
expect_error "--dx" generate "$mesh" --dx -8
expect_error "--dx" generate "$mesh" --dx nan
expect_error "--dx" generate "$mesh" --dx inf
expect_error "--dx" generate "$mesh" --dx eight
expect_error "--scale" generate "$mesh" --dx 8 --scale 0
expect_error "--scale" generate "$mesh" --dx 8 --scale -1
expect_error "--steps" generate "$mesh" --dx 8 --steps -1
expect_error "--steps" generate "$mesh" --dx 8 --steps 1.5
expect_error "--tolerance" generate "$mesh" --dx 8 --steps 10 --tolerance 0.01
expect_error "format" generate "$mesh" --dx 8 --format vtp,stl
expect_error "--translate" generate "$mesh" --dx 8 --translate 1,2
expect_error "--translate" generate "$mesh" --dx 8 --translate 1,2,three
expect_error "--threads" generate "$mesh" --dx 8 --threads -2
expect_error "--refinement" generate "$mesh" --dx 8 --refinement 0
expect_error "--perturbation" generate "$mesh" --dx 8 --perturbation 5
expect_error "does not exist" generate "$work/no_such_mesh.stl" --dx 8
head -c 100000 "$mesh" >"$work/truncated.stl"
expect_error "truncated" generate "$work/truncated.stl" --dx 8
head -c 3000 /dev/urandom >"$work/garbage.stl"
expect_error "garbage.stl" generate "$work/garbage.stl" --dx 8
: >"$work/empty.stl"
expect_error "empty.stl" generate "$work/empty.stl" --dx 8
printf 'solid bad\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid bad\n' \
    >"$work/nan.stl"
expect_error "nan" generate "$work/nan.stl" --dx 8
echo "not a mesh" >"$work/mesh.txt"
expect_error "mesh.txt" generate "$work/mesh.txt" --dx 8
expect_error "directory" generate "$work" --dx 8
expect_error "memory" generate "$mesh" --dx 0.001
expect_error "memory" generate "$mesh" --dx 0.001 --dry-run
touch "$work/a_file"
expect_error "output folder" generate "$mesh" --dx 8 --steps 1 --out "$work/a_file/sub"
# Messages that name the problem in one line.
printf '<VTKFile type="PolyData"><PolyData><Piece NumberOfPoints="3"' >"$work/cut.vtp"
expect_error "cut.vtp" generate "$work/cut.vtp" --dx 1
check "a damaged VTP is one error line (not Simbody's nested exception dump)" \
    bash -c "[ \$(wc -l <'$work/bad.err') -eq 1 ] && grep -q 'never closes' '$work/bad.err' && ! grep -q 'SimTK Exception' '$work/bad.err'"
cp "$mesh" "$work/binary_stl.obj"
run renamed generate "$work/binary_stl.obj" --dx 8 --dry-run
check "a binary STL named .obj is read as STL (by its content): 81920 triangles (exit $status)" \
    bash -c "[ $status -eq 0 ] && grep -q 'triangles  *81920' '$work/renamed.out'"
expect_error "empty value" generate "$mesh" --dx 8 --out ""
expect_error "empty value" generate "$mesh" --dx 8 --out=
expect_error "dx = 200 (" generate "$mesh" --dx 200 --steps 1 --out big_dx
# The output folder is checked (made and locked) before the mesh is read.
expect_error "output folder" generate "$work/no_such_mesh.stl" --dx 8 --out "$work/a_file"
expect_error "does not exist" generate "$work/no_such_mesh.stl" --dx 8 --out fresh_folder
check "a failed run leaves no output folder it made" bash -c "[ ! -e '$work/bad/fresh_folder' ]"
check "bad input left no particle file" bash -c "! find '$work/bad' -name 'particles.*' | grep -q ."

echo "$((checks - failures)) passed, $failures failed"
[ $failures -eq 0 ]
