#!/usr/bin/env bash
# Installs every Debian package hexloom needs. Idempotent: re-running installs nothing new.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libtbb-dev
  libexodusii-dev libnetcdf-dev netcdf-bin
  libboost-dev libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libglpk-dev libcairo2-dev libnglib-dev
  python3 python3-netcdf4 python3-vtk9 python3-numpy python3-meshio
  gmsh gmsh-doc
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then echo "setup: all packages present"; exit 0; fi
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: installed ${#missing[@]} packages"
