#!/usr/bin/env bash
# bodyfit: install what is missing, build, and run the main job, the tests or the benchmarks.
#   ./bodyfit.sh run [case options]   sphere relaxation at R/20 (see --help for the options)
#   ./bodyfit.sh test                 every unit and regression test (ctest)
#   ./bodyfit.sh bench                the benchmarks in bench/
#   ./bodyfit.sh install PREFIX       builds, then installs the libraries, headers, CMake package,
#                                     the bodyfit command, the Python module and the assets to PREFIX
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

# Quiet unless it fails: the log is kept in the build folder and shown on failure.
build() {
    mkdir -p "$BUILD_DIR"
    local log=$BUILD_DIR/build.log
    echo "bodyfit.sh: building in $BUILD_DIR (a first build takes several minutes; log: $log)"
    if ! { cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release && cmake --build "$BUILD_DIR" --parallel "$(nproc)"; } >"$log" 2>&1; then
        tail -n 60 "$log" >&2
        echo "bodyfit.sh: the build failed (whole log: $log)" >&2
        exit 1
    fi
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
    install)
        [ $# -eq 1 ] || { echo "bodyfit.sh: install needs one argument, the prefix (e.g. \$HOME/bodyfit)" >&2; exit 2; }
        install_missing_packages
        build
        cmake --install "$BUILD_DIR" --prefix "$1" >"$BUILD_DIR/install.log"
        echo "bodyfit.sh: installed to $1 (find_package(bodyfit) with CMAKE_PREFIX_PATH=$1)"
        ;;
    *)
        sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
        exit 2
        ;;
esac
