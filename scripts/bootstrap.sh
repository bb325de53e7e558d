#!/usr/bin/env bash
# vtr set-up: installs missing Debian packages, configures and builds, then
#   bootstrap.sh run   [vtr run args...]  -> runs the default scenario, writes its report.html and
#                                            prints the run directory
#   bootstrap.sh test                      -> runs the whole test suite through ctest (asan:
#                                            without label release-only)
#   bootstrap.sh build                     -> only installs and builds
#   bootstrap.sh bench                     -> installs (with the MuJoCo peer) and builds; bench/run
#   bootstrap.sh fuzz                      -> installs (with clang and libFuzzer) and builds the
#                                            preset fuzz; scripts/fuzz_smoke.sh runs the targets
# Environment: VTR_BUILD_DIR (default build/PRESET), VTR_PRESET (default release; "asan" for
# ASan+UBSan with clang, which also builds the fuzz targets; "fuzz" for mode fuzz).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

packages=(
  cmake ninja-build g++ pkg-config lld
  libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libtinygltf-dev libstb-dev libpng-dev libassimp-dev libosmesa6-dev libplplot-dev plplot-driver-cairo
  libboost-dev libpcg-cpp-dev libgtest-dev libbenchmark-dev clang-format
  libopencv-dev libopen3d-dev
)
# The test suite also opens the HTML reports in headless Chromium (tests/integration/report_test)
# and smoke-runs every benchmark, the MuJoCo peer included (bench/CMakeLists.txt). The cluster
# test (label cluster) starts its own one-node SLURM: munged, slurmctld and slurmd.
if [ "${1:-build}" = test ]; then packages+=(chromium fonts-liberation libmujoco-dev slurm-wlm munge); fi
# bench/run: the MuJoCo renderer is the peer that the rendering benchmarks compare against.
if [ "${1:-build}" = bench ]; then packages+=(libmujoco-dev); fi
# tests/fuzz: libFuzzer and the sanitizer runtimes come with Debian's clang 14. The asan preset is
# clang too: its one build serves the sanitizer suite and the fuzz targets (.ci/run).
if [ "${1:-build}" = fuzz ] || [ "${VTR_PRESET:-}" = asan ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "vtr setup: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

preset=${VTR_PRESET:-release}
if [ "${1:-build}" = fuzz ]; then preset=${VTR_PRESET:-fuzz}; fi
build_dir=${VTR_BUILD_DIR:-build/$preset}
jobs=$(nproc)
cmake --preset "$preset" -B "$build_dir" >&2
cmake --build "$build_dir" -j "$jobs" >&2

if [ "$preset" = asan ]; then
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0}
fi

mode=${1:-build}
shift || true
case "$mode" in
  build | bench | fuzz) ;;
  run)
    # The main job: the default scenario, then its report (RUN/report.html); prints RUN.
    set +e
    run_dir=$("$build_dir/apps/vtr" run "$@")
    code=$?
    set -e
    if [ -n "$run_dir" ] && [ -f "$run_dir/summary.json" ]; then
      "$build_dir/apps/vtr" report "$run_dir" >&2 || true
    fi
    [ -n "$run_dir" ] && echo "$run_dir"
    exit "$code"
    ;;
  test)
    # The asan run leaves out label release-only: determinism and process-level tests whose code
    # other tests run under the sanitizers (tests/CMakeLists.txt); the release run has them all.
    exclude=()
    if [ "$preset" = asan ]; then exclude=(-LE release-only); fi
    cd "$build_dir" && exec ctest --output-on-failure -j "$jobs" "${exclude[@]}" "$@"
    ;;
  *) echo "usage: $0 {build|bench|fuzz|run|test} [args...]" >&2; exit 2 ;;
esac
