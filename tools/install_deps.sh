#!/usr/bin/env bash
# Installs the Debian packages robosandbox builds, tests and benchmarks with.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev liburdfdom-tools libtinyxml-dev libconsole-bridge-dev
  libosmesa6-dev libpng-dev libdeflate-dev libjpeg-dev libassimp-dev
  catch2 libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libbenchmark-dev liborocos-kdl-dev libkdl-parser-dev
  libcairo2-dev fonts-dejavu-core
  libmujoco-dev  # benchmark only: MuJoCo's renderer beside ours (tools/bench/render_bench.cpp, loaded at run time)
)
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
