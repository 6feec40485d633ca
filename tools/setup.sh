#!/usr/bin/env bash
# Installs the Debian packages spinfin needs, only those missing (a second run does nothing).
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev libtbb-dev nlohmann-json3-dev
          libnlopt-cxx-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libboost-dev libpng-dev
          python3 python3-matplotlib python3-numpy libopenmpi-dev openmpi-bin
          python3-dev pybind11-dev python3-pandas python3-pytest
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
# The Python package spinfin (README "From Python"): build/python put on the system Python's path
# by a .pth file in its site-packages (the last clone set up wins).
python_dir="$(cd "$(dirname "$0")/.." && pwd)/build/python"
site_dir=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
if [[ "$(cat "$site_dir/spinfin.pth" 2>/dev/null)" != "$python_dir" ]]; then
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  # Not fatal: without the rights the package is still usable with PYTHONPATH=build/python.
  if { $sudo mkdir -p "$site_dir" && echo "$python_dir" | $sudo tee "$site_dir/spinfin.pth" >/dev/null; } 2>/dev/null; then
    echo "setup: $site_dir/spinfin.pth -> $python_dir (import spinfin)" >&2
  else
    echo "setup: note: cannot write $site_dir/spinfin.pth; use PYTHONPATH=$python_dir for import spinfin" >&2
  fi
fi
