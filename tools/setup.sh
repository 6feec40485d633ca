#!/usr/bin/env bash
# Installs the Debian packages spinfin needs, only those missing (a second run does nothing).
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev libtbb-dev nlohmann-json3-dev
          libnlopt-cxx-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libboost-dev libpng-dev
          python3 python3-matplotlib python3-numpy libopenmpi-dev openmpi-bin
          chromium)  # chromium: the test that opens `spinfin report DIR` pages headless
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
