#!/usr/bin/env bash
# One entry point for a fresh Debian machine:
#   scripts/kosei.sh run    install missing Debian packages, build, open the viewer on the demo
#   scripts/kosei.sh test   install missing Debian packages, build, run the whole test suite,
#                           then build it again with ASan + UBSan and run it once more
# Extra arguments after `run` are passed to the viewer (e.g. two BVH files).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${KOSEI_BUILD_DIR:-$here/build}"
jobs="${KOSEI_JOBS:-$(nproc)}"

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev nlohmann-json3-dev libglm-dev libtinygltf-dev libstb-dev
  libglfw3-dev libimgui-dev libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0
  libgtest-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy  # the Python module (python/, tests/python)
  python3-distributed python3-matplotlib  # kosei_dask, examples/ (ctest python_dask, example_analyse_folder)
  time  # GNU time: bench/corpus_throughput.py's peak memory
  clang libclang-rt-14-dev  # the fuzz targets (scripts/fuzz.sh, ctest fuzz_readers)
  slurm-wlm munge  # a single-node Slurm cluster for scripts/slurm (ctest slurm_array)
)
# Node.js runs the glTF validator the tests use. These count as present when the commands are:
# NodeSource's nodejs package bundles npm and conflicts with Debian's npm package.
node_packages=(nodejs npm)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  command -v node >/dev/null && command -v npm >/dev/null || missing+=("${node_packages[@]}")
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "kosei: installing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The Khronos glTF validator (npm package gltf-validator, pinned by tests/tools/package-lock.json).
install_test_tools() {
  [ -d "$here/tests/tools/node_modules/gltf-validator" ] && return 0
  echo "kosei: installing the glTF validator (npm ci in tests/tools)"
  (cd "$here/tests/tools" && npm ci --no-audit --no-fund)
}

configure_and_build() {
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  cmake --build "$build" -j "$jobs"
}

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer (issue 7), in a
# build of its own (optimised, so that it runs in minutes), without the Python module (an ASan
# library cannot load into an interpreter that was not started with the ASan runtime). The fuzz
# targets are sanitized builds already and do not run twice. KOSEI_SANITIZE_TESTS=0 skips this
# pass (quick local runs).
sanitized_tests() {
  [ "${KOSEI_SANITIZE_TESTS:-1}" = 0 ] && return 0
  local san="${KOSEI_SANITIZE_BUILD_DIR:-$build-sanitize}"
  cmake -S "$here" -B "$san" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKOSEI_SANITIZE=ON \
    -DKOSEI_BUILD_BENCH=OFF -DKOSEI_BUILD_PYTHON=OFF
  cmake --build "$san" -j "$jobs"
  UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir "$san" --output-on-failure -j "$jobs"
}

cmd="${1:-}"
shift || true
case "$cmd" in
  run)
    install_packages
    configure_and_build
    exec "$build/app/kosei" "$@"
    ;;
  test)
    install_packages
    install_test_tools
    configure_and_build
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
    sanitized_tests
    ;;
  *)
    echo "usage: scripts/kosei.sh run [FILES...] | test" >&2
    exit 2
    ;;
esac
