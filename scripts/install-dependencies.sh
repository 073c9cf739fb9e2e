#!/usr/bin/env bash
# Install the Debian 12 packages ljcz needs, only those missing.
# Runs as root, or through sudo when that exists.
set -euo pipefail

packages=(
  build-essential cmake          # compiler and build system
  libdeal.ii-dev                 # deal.II 9.4 with Trilinos, PETSc, p4est, MPI, UMFPACK
  libmumps-dev                   # MUMPS headers for the condensed interface solver
  libopenblas0-pthread           # optimised BLAS for MUMPS and LAPACK (measured 2x on the condensed solver)
  openmpi-bin                    # mpirun: the MPI-equals-serial test
  gmsh                           # meshes read through Geometry/Mesh file
  python3 python3-matplotlib     # test checks and benchmark plots
)

missing=()
for package in "${packages[@]}"; do
  [[ $package == \#* ]] && continue
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "ljcz: all Debian packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "ljcz: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi

echo "ljcz: installing ${missing[*]}"
"${as_root[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
