#!/usr/bin/env bash
# install-deps.sh -- install the Debian 12 packages needed to build, test and validate
# Polyhedral_dual_mesh_3. Runs apt-get only as root and only if a package is missing.
set -euo pipefail

# clang and libclang-rt-14-dev: libFuzzer and the sanitizers' runtime for scripts/fuzz.sh;
# doxygen: the manual (target doc, built by scripts/test.sh; MathJax formulas, no LaTeX)
PACKAGES=(build-essential cmake libcgal-dev libboost-dev libgmp-dev libmpfr-dev
          libeigen3-dev libtet1.5-dev libtbb-dev openfoam python3 time ca-certificates
          clang libclang-rt-14-dev doxygen)

missing=()
for p in "${PACKAGES[@]}"; do
    if ! dpkg -s "$p" >/dev/null 2>&1; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all packages present"
    exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: not root; skipping apt-get. Missing: ${missing[*]}" >&2
    echo "install-deps: as root run: apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 0
fi

apt-get update
DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${PACKAGES[@]}"
