#!/usr/bin/env bash
# Install every Debian package scansim needs to build, test and run (Debian bookworm).
# Idempotent: installs only what is missing; runs apt-get update at most once.
# Works as root, or through sudo otherwise.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libsimbody-dev        # multibody plant (Simbody 3.7)
  libsundials-dev       # CVODE and ARKODE (Simbody engine) and IDA (bond-graph engine), static libs
  liblapack-dev libblas-dev  # the engines' and the rig's block LU (numerics/num_lu.h; also Simbody's)
  libosmesa6-dev        # off-screen OpenGL frames
  libcairo2-dev         # the frames' heads-up overlay (text and strip chart)
  fonts-dejavu-core     # the overlay's font (DejaVu Sans Mono, found through fontconfig)
  libpng-dev            # PNG writing
  libyaml-dev           # scene and bond-graph files
  libdouble-conversion-dev  # shortest round-trip numbers in the CSV tables (render/csv.c)
  libplplot-dev plplot-driver-cairo   # plots (PNG through cairo)
  libcmocka-dev         # unit tests
  graphviz              # scansim bg dot | dot -Tpng
  libgsl-dev            # sweeps: the designs' random numbers and normal quantiles (study/)
  libnlopt-dev          # scansim tune: global and local derivative-free optimisers (study/)
  libopenmpi-dev openmpi-bin  # scansim sweep under mpirun (study/; optional at configure time)
  clang libclang-rt-dev # make fuzz (libFuzzer) and make test-tsan (ThreadSanitizer): the compiler and its sanitizer runtimes
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
echo "setup-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
