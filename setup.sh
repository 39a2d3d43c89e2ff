#!/usr/bin/env bash
# Installs the Debian 12 packages devo needs; safe to run again (installs only what is missing).
#   ./setup.sh         what building devo and running it needs (README, command 1)
#   ./setup.sh --dev   that and what developing it needs: the test suite and benchmarks, the
#                      fuzzers, the style check, the Cortex-M3 toolchain and emulator, and the
#                      fresh-machine check (README, command 2; .ci/run)
# Needs root, or sudo. Exits 1 with a one-line reason where it cannot install, 2 on bad usage.
set -euo pipefail

# Building and running devo.
run_packages=(
  build-essential cmake ninja-build pkg-config   # toolchain (g++ also builds the C++ engine's genomes)
  antlr4 libantlr4-runtime-dev uuid-dev          # grammar tool (4.7.2) and C++ runtime (4.9), which
                                                 # links libuuid without depending on uuid-dev
  libcli11-dev libfmt-dev                        # command line, text formatting
  libcgal-dev libyaml-cpp-dev nlohmann-json3-dev # simulator: neighbourhoods, experiments, summaries
  libeigen3-dev                                  # experiments: shape checks (principal axes)
)
# Developing devo.
dev_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev     # unit and golden tests, benchmarks
  clang-14 libclang-rt-14-dev                    # libFuzzer for the fuzz targets
  clang-format git                               # the style check run by CI (over git ls-files)
  gcc-arm-none-eabi qemu-system-arm              # Cortex-M3 firmware build and its emulated run
  debootstrap                                    # tests/fresh-machine.sh
)

die() {
  echo "setup: $*" >&2
  exit 1
}

packages=("${run_packages[@]}")
case "${1-}" in
"") ;;
--dev) packages+=("${dev_packages[@]}") ;;
-h | --help) sed -n '2,7p' "$0"; exit 0 ;;
*) echo "setup: unknown option '$1' (use no option, or --dev for the test suite)" >&2; exit 2 ;;
esac
[ $# -le 1 ] || { echo "setup: one option at most (got $*)" >&2; exit 2; }

command -v dpkg-query > /dev/null && command -v apt-get > /dev/null \
  || die "this is not a Debian system (no dpkg/apt-get); install the packages named in setup.sh by hand"

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo > /dev/null \
    || die "${#missing[@]} packages to install, and you are neither root nor have sudo: run it as root: su -c '$0${1:+ $1}'"
  as_root=(sudo)
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
echo "setup: apt-get update"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q --error-on=any \
  || die "apt-get update failed: the package archive cannot be reached (network, proxy or /etc/apt/sources.list)"
# apt-get prints what it downloads and sets up as it goes: a first run fetches a few hundred MB.
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
  -o Dpkg::Use-Pty=0 "${missing[@]}" \
  || die "apt-get install failed (its reason is above)"
echo "setup: done"
