#!/usr/bin/env bash
# Installs the Debian packages the build needs, only those missing. Sourced or run by
# tools/demo.sh and tools/test.sh so that a fresh Debian 12 machine needs nothing else.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsundials-dev      # CVODES, statically linked into the FMUs (stiff integration)
  libeigen3-dev        # linear algebra
  libxml2-dev          # modelDescription.xml parsing in fmumaster and the schema tests
  libminizip-dev zlib1g-dev  # .fmu (zip) extraction in fmumaster
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev     # benchmarks
  binutils             # readelf / nm for the binary audit tests
  valgrind             # memcheck of the FMU lifecycle in CI (tools/memcheck.sh)
  debootstrap          # a Debian 11 root to load the FMUs under glibc 2.31 (tools/old_glibc.sh)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "Installing missing packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
