#!/usr/bin/env bash
# Installs meshq's build dependencies from Debian's packages (run as root or with sudo available).
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libsuitesparse-dev libopenblas0-pthread libgtest-dev libbenchmark-dev
          libcli11-dev libpng-dev
          nlohmann-json3-dev clang libclang-rt-14-dev libomp-dev python3
          pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest python3-setuptools python3-pip
          python3-venv python3-matplotlib python3-distributed)
# MESHQ_SETUP_PEERS=1: also CGAL and OpenMesh, two of the peers bench/peers/ measures against (optional).
if [ "${MESHQ_SETUP_PEERS:-0}" = 1 ]; then packages+=(libcgal-dev libopenmesh-dev); fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if ! dpkg -s "${packages[@]}" >/dev/null 2>&1; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq "${packages[@]}"
fi
