#!/usr/bin/env bash
# Installs the built project into a temporary prefix, builds examples/my_first_case against it
# with find_package(bodyfit) (nothing of the source or build tree on its paths), runs it on the
# installed sphere asset and checks the particles it made.
#   check_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
fail() { echo "check_install: $*" >&2; exit 1; }

cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" || fail "cmake --install failed (see $work/install.log)"
for file in lib/cmake/bodyfit/bodyfitConfig.cmake lib/cmake/bodyfit/bodyfitConfigVersion.cmake \
            lib/libbodyfit3d.a lib/libbodyfit2d.a include/bodyfit/shared/bodyfit.h bin/bodyfit \
            share/bodyfit/assets/sphere_R40.stl; do
    [ -f "$prefix/$file" ] || fail "the installation lacks $file"
done
# Nothing installed may point back into the tree it was built from (the prefix itself may lie
# inside it, hence the folders src/ and assets/).
for tree in "$source_dir/src" "$source_dir/assets"; do
    if grep -rlF "$tree" "$prefix/lib/cmake" "$prefix/include" >/dev/null; then
        fail "installed CMake files or headers name $tree: $(grep -rlF "$tree" "$prefix/lib/cmake" "$prefix/include" | head -3)"
    fi
    if strings "$prefix/lib/libbodyfit3d.a" "$prefix/lib/libbodyfit2d.a" | grep -qF "$tree"; then
        fail "the installed libraries hold the path $tree"
    fi
done

# The example, copied out of the repository so that only the installation can be found.
cp -r "$source_dir/examples/my_first_case" "$work/my_first_case"
cmake -S "$work/my_first_case" -B "$work/my_first_case/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configuring the example failed"; }
cmake --build "$work/my_first_case/build" --parallel "$(nproc)" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building the example failed"; }

# R = 40 at dx = 8.
out=$work/run
"$work/my_first_case/build/my_first_case" --mesh "$prefix/share/bodyfit/assets/sphere_R40.stl" --dx 8 --steps 100 \
    --output "$out" >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "the example exited non-zero"; }
for file in my_body_particles.vtp my_body_particles.csv my_body_particles.reload my_body_history.csv; do
    [ -s "$out/$file" ] || fail "the example did not write $file"
    grep -qF "$out/$file" "$work/run.log" || fail "the example does not name $file among the files written"
done
# The same lattice, perturbation and steps through the installed command: the same particles.
particles=$(($(wc -l <"$out/my_body_particles.csv") - 1))
"$prefix/bin/bodyfit" generate "$prefix/share/bodyfit/assets/sphere_R40.stl" --dx 8 --steps 100 --format csv \
    --out "$work/cli" --quiet >"$work/cli.log" 2>&1 || { cat "$work/cli.log"; fail "the installed bodyfit command failed"; }
cli_particles=$(($(wc -l <"$work/cli/particles.csv") - 1))
[ "$particles" -eq "$cli_particles" ] && [ "$particles" -gt 0 ] \
    || fail "the example made $particles particles, the bodyfit command $cli_particles from the same lattice"
# Every particle inside the sphere (surface bounding keeps them dx/2 under the surface).
awk -F, 'NR > 1 && sqrt($1*$1 + $2*$2 + $3*$3) > 40 { bad++ } END { exit bad > 0 }' "$out/my_body_particles.csv" \
    || fail "particles outside the sphere"

# The example's bad input: a clear message and exit status 2.
set +e
"$work/my_first_case/build/my_first_case" --mesh "$work/missing.stl" --dx 8 --output "$out" >"$work/bad.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] || fail "a missing mesh gave exit status $status, not 2"
grep -q "missing.stl" "$work/bad.log" || fail "the message for a missing mesh does not name the file: $(cat "$work/bad.log")"
# The 2-D library: a square with a square hole, (1 - 0.4^2) / 0.05^2 = 336 lattice cells, all
# cell centres off the polygon's edges (which lie on cell faces), so exactly 336 particles.
cp -r "$source_dir/tests/install/two_d_case" "$work/two_d_case"
cmake -S "$work/two_d_case" -B "$work/two_d_case/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure_2d.log" 2>&1 || { cat "$work/configure_2d.log"; fail "configuring the 2-D program failed"; }
cmake --build "$work/two_d_case/build" >"$work/build_2d.log" 2>&1 || { cat "$work/build_2d.log"; fail "building the 2-D program failed"; }
result=$(cd "$work" && "$work/two_d_case/build/two_d_case") || fail "the 2-D program exited non-zero: $result"
[ "$result" = "particles 336 outside 0" ] || fail "the 2-D program printed '$result', not 'particles 336 outside 0'"

# The fluid tutorial's case (docs/fluid_case.md): the dam break with a porous screen of its own,
# built against the installation. The screen holds water back: less of it is past the screen at
# 1.5 s than without it, and without it the front has reached the far wall (5.366 H) by then.
cp -r "$source_dir/examples/my_dam_break" "$work/my_dam_break"
cmake -S "$work/my_dam_break" -B "$work/my_dam_break/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure_dam_break.log" 2>&1 || { cat "$work/configure_dam_break.log"; fail "configuring my_dam_break failed"; }
cmake --build "$work/my_dam_break/build" --parallel "$(nproc)" >"$work/build_dam_break.log" 2>&1 || { cat "$work/build_dam_break.log"; fail "building my_dam_break failed"; }
for drag in 20 0; do
    "$work/my_dam_break/build/my_dam_break" --resolution 20 --end-time 1.5 --screen-drag $drag --output "$work/dam_break_$drag" \
        >"$work/dam_break_$drag.log" 2>&1 || { cat "$work/dam_break_$drag.log"; fail "my_dam_break --screen-drag $drag exited non-zero"; }
done
last() { tail -1 "$work/dam_break_$1/my_dam_break.csv"; }
awk -F, -v a="$(last 20)" -v b="$(last 0)" 'BEGIN { split(a, s, ","); split(b, n, ",");
    exit !(s[1] == 1.5 && n[1] == 1.5 && s[3] < n[3] && n[2] > 5.0 * 0.6) }' ||
    fail "my_dam_break: with the screen '$(last 20)', without '$(last 0)' (time, front, share past the screen)"
set +e
"$work/my_dam_break/build/my_dam_break" --screen-drag -1 --output "$work/dam_break_bad" >"$work/dam_break_bad.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] && grep -q "screen-drag must lie in" "$work/dam_break_bad.log" || fail "my_dam_break --screen-drag -1 gave status $status"

# The installed command and Python module, from the prefix alone.
module=$(find "$prefix/lib" -path "*dist-packages/bodyfit*.so" | head -1)
if [ -n "$module" ]; then
    PYTHONPATH=$(dirname "$module") /usr/bin/python3 -c "
import bodyfit, sys
run = bodyfit.generate(sys.argv[1], dx=8.0, steps=20)
assert bodyfit.__file__.startswith(sys.argv[2]), bodyfit.__file__
assert len(run['volumes']) == $particles, len(run['volumes'])
" "$prefix/share/bodyfit/assets/sphere_R40.stl" "$prefix" || fail "the installed Python module does not import or run"
fi
echo "check_install: installed to $prefix; my_first_case built against it made $particles particles"
