#!/usr/bin/env bash
# Installs the Debian packages devo needs to build and test; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # toolchain
  antlr4 libantlr4-runtime-dev                   # grammar tool (4.7.2) and C++ runtime (4.9)
  libcli11-dev libfmt-dev                        # command line, text formatting
  libcgal-dev libyaml-cpp-dev nlohmann-json3-dev # simulator: neighbourhoods, experiments, summaries
  libgtest-dev libgmock-dev libbenchmark-dev    # unit and golden tests, benchmarks
  clang-14 libclang-rt-14-dev                    # libFuzzer for the fuzz targets
  clang-format                                   # the style check run by CI
  gcc-arm-none-eabi qemu-system-arm              # Cortex-M3 firmware build and its emulated run
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
