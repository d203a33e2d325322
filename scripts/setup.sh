#!/usr/bin/env bash
# Installs everything cstab needs to build, test and benchmark, from Debian's packages.
# Runs as root (or through sudo), non-interactive, idempotent: a second run installs nothing
# and does not touch the network.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev            # linear algebra (public headers speak Eigen)
  libyaml-cpp-dev          # problem files
  nlohmann-json3-dev       # reports
  libcli11-dev             # command lines
  catch2                   # tests (Catch2 v2, Catch2::Catch2WithMain)
  libbenchmark-dev         # bench/
  libnlopt-cxx-dev coinor-libipopt-dev libcgal-dev libboost-dev libtbb-dev
  liburdfdom-dev libtinyxml-dev   # URDF (TinyXML for line numbers of XML errors)
  liborocos-kdl-dev libmpfr-dev   # test oracles: an independent dynamics library, high precision
  gnuplot-nox
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
echo "setup: installing ${missing[*]}"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
