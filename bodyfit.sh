#!/usr/bin/env bash
# bodyfit: install what is missing, build, and run the main job, the tests or the benchmarks.
#   ./bodyfit.sh run [case options]   sphere relaxation at R/20 (see --help for the options)
#   ./bodyfit.sh test                 every unit and regression test (ctest)
#   ./bodyfit.sh bench                the benchmarks in bench/
# Works as root or through sudo on Debian 12; safe to run again (installs and builds incrementally).
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"

PACKAGES=(g++ make cmake libsimbody-dev libeigen3-dev libtbb-dev libboost-dev libboost-program-options-dev libgtest-dev
          libhdf5-dev python3-dev python3-pybind11 python3-numpy python3-pytest python3-h5py)
BUILD_DIR=${BODYFIT_BUILD_DIR:-build}

install_missing_packages() {
    local missing=()
    for package in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    local as_root=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null || { echo "bodyfit.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
        as_root=(sudo)
    fi
    echo "bodyfit.sh: installing ${missing[*]}"
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
    cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$BUILD_DIR" --parallel "$(nproc)"
}

command=${1:-}
[ $# -gt 0 ] && shift
case "$command" in
    run)
        install_missing_packages
        build
        exec "$BUILD_DIR/tests/3d_examples/test_3d_sphere_relaxation/test_3d_sphere_relaxation" --output output "$@"
        ;;
    test)
        install_missing_packages
        build
        ctest --test-dir "$BUILD_DIR" --output-on-failure "$@"
        ;;
    bench)
        install_missing_packages
        build
        for resolution in 20 40; do
            "$BUILD_DIR/bench/bench_sphere_relaxation" --resolution "$resolution" "$@"
        done
        for geometry in heart stent_ps; do
            "$BUILD_DIR/bench/bench_cad_geometry" --geometry "$geometry" "$@"
        done
        ;;
    *)
        sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
        exit 2
        ;;
esac
