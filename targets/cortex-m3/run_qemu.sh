#!/usr/bin/env bash
# Runs the semihosted probe (qemu_probe.elf, built by build.sh) on QEMU's lm3s6965evb and
# checks that the emulated Cortex-M3 ran every step and exited with 0, then builds the same
# scene with the host compiler (host_trace) and requires the two traces to be identical.
#   targets/cortex-m3/run_qemu.sh [BUILD_DIR]      (default: build-m3)
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$(cd "${1:-$root/build-m3}" && pwd)"
# shellcheck source=/dev/null
source "$build/probe_config.sh"

qemu="${QEMU:-qemu-system-arm}"
command -v "$qemu" > /dev/null || { echo "run_qemu: $qemu not found" >&2; exit 1; }
elf="$build/qemu_probe.elf"
[ -f "$elf" ] || { echo "run_qemu: $elf missing (run build.sh first)" >&2; exit 1; }

status=0
# The program's semihosted output goes to a file of its own (QEMU's console would mix it with
# QEMU's own messages on stdout or stderr, depending on the terminal).
rm -f "$build/qemu.out"
timeout 60 "$qemu" -M lm3s6965evb -nographic -monitor none -serial none \
    -chardev file,id=semihost,path="$build/qemu.out" \
    -semihosting-config enable=on,target=native,chardev=semihost -kernel "$elf" \
    > "$build/qemu.log" 2>&1 < /dev/null || status=$?
if [ "$status" -ne 0 ]; then
    echo "run_qemu: QEMU exited with $status (124: timed out)" >&2
    tail -n 5 "$build/qemu.out" "$build/qemu.log" >&2
    exit 1
fi
grep '^step ' "$build/qemu.out" > "$build/qemu.trace" || true
steps=$(wc -l < "$build/qemu.trace")
if [ "$steps" -ne "$DEVO_PROBE_STEPS" ]; then
    echo "run_qemu: expected $DEVO_PROBE_STEPS trace lines, got $steps" >&2
    exit 1
fi

# The same core sources, the same capacities, the same embedded image, built for the host.
cxx="${CXX:-c++}"
# shellcheck disable=SC2086
"$cxx" -std=c++20 -O2 -Wall -Wextra -I"$root" $DEVO_M3_CAPACITIES \
    "$root"/runtime/core/*.cpp "$here/probe_scenario.cpp" "$here/host_trace.cpp" \
    "$DEVO_GENOME_SOURCE" -o "$build/host_trace"
"$build/host_trace" "$DEVO_PROBE_STEPS" > "$build/host.trace"
if ! diff -u "$build/host.trace" "$build/qemu.trace" > "$build/trace.diff"; then
    echo "run_qemu: the emulated Cortex-M3 and the host disagree:" >&2
    head -20 "$build/trace.diff" >&2
    exit 1
fi

stack=$(sed -n 's/^stack used: //p' "$build/qemu.out")
stack_size=$(sed -n 's/^stack size: //p' "$build/qemu.out")
echo "run_qemu: lm3s6965evb ran $steps steps of $DEVO_GENOME_NAME, exit 0;" \
     "trace identical to the host's (digest $(tail -1 "$build/qemu.trace" | awk '{print $NF}'));" \
     "stack high-water $stack of $stack_size bytes"
