#!/usr/bin/env bash
# Installs the Debian packages robosandbox builds and runs with, and npm with three.js (the player `robosandbox
# view` embeds) in tools/npm; with --tests also those that only the tests and the benchmarks need (Catch2, Google
# Benchmark, KDL, MuJoCo, Chromium, clang, Slurm, Blender, the npm package gltf-validator in tools/npm). Does
# nothing for packages already there.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GLTF_VALIDATOR=gltf-validator@2.0.0-dev.3.10  # the Khronos glTF validator; npm has only 2.0.0 pre-releases
THREE=three@0.187.0  # three.js, the player of `robosandbox view` (CMake copies its modules into the build tree)
tests=false
packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  libosmesa6-dev libpng-dev libdeflate-dev libjpeg-dev libassimp-dev
  libegl-dev libopengl-dev libegl-mesa0  # the EGL drawing path (--gl egl): EGL, glvnd's libOpenGL, Mesa's EGL
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libompl-dev  # motion planning (plan/)
  libcairo2-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libswscale-dev  # videos (H.264 in MP4)
  pybind11-dev python3-dev python3-numpy  # the Python package (python/)
)
case "${1:-}" in
  --tests)
    packages+=(
      catch2
      libbenchmark-dev liborocos-kdl-dev libkdl-parser-dev  # benchmarks, and KDL as the tests' reference
      libmujoco-dev  # benchmark only: MuJoCo's renderer beside ours (tools/bench/render_bench.cpp)
      python3-pytest python3-mypy  # the Python package's tests and its type stub's check (python3 -m mypy)
      ffmpeg  # ffprobe and ffmpeg decode the videos in the tests
      nodejs  # runs the glTF validator (tests/render/validate_gltf.js)
      chromium  # loads the pages of `robosandbox view` headless (tests/render/view_test.cpp)
      clang libclang-rt-14-dev  # the sanitizer build and the libFuzzer targets (tools/fuzz) in .ci/run
      slurm-wlm munge  # a single-node Slurm cluster for the job-array test (tests/tools/test_slurm_array.py)
      blender  # imports the .glb files with its own glTF importer (tests/tools/test_gltf_blender.py)
    )
    tests=true ;;
  "") ;;
  *) echo "install_deps.sh: unknown argument '$1' (expected nothing or --tests)" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Debian's nodejs comes without npm (NodeSource's has it)
if ! command -v npm >/dev/null; then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends npm
fi
# the npm packages into tools/npm (git-ignored): three.js, which CMake copies into the build tree, and with
# --tests the validator, where the tests look for it
[[ -f "$ROOT/tools/npm/node_modules/three/package.json" ]] ||
  npm install --prefix "$ROOT/tools/npm" --no-audit --no-fund --loglevel=error "$THREE"
if $tests; then
  [[ -f "$ROOT/tools/npm/node_modules/gltf-validator/package.json" ]] ||
    npm install --prefix "$ROOT/tools/npm" --no-audit --no-fund --loglevel=error "$GLTF_VALIDATOR"
fi
