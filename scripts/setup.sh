#!/usr/bin/env bash
# Installs every Debian package nbv_explore needs to build, test and run.
# Idempotent: returns at once when everything is already present.
set -euo pipefail

packages=(
    build-essential cmake pkg-config git clang-format black cmake-format
    libompl-dev ompl-demos
    liboctomap-dev libfcl-dev libeigen3-dev
    libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libgtest-dev libbenchmark-dev
    libpng-dev zlib1g-dev
    libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libcairo2-dev
    clang-tidy clang-14 libclang-rt-14-dev
    python3 python3-matplotlib python3-pytest python3-dev python3-numpy python3-pybind11
    doxygen
)

missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$package")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
