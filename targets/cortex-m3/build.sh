#!/usr/bin/env bash
# The Cortex-M3 check, one command (docs/firmware-build.md):
#   - cross-compiles the agent core and VM with arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -Os,
#     freestanding, with only the compiler's freestanding headers reachable (the build fails if
#     the core includes a host header), and proves with the same flags that host headers fail;
#   - links the LPC1768 size probe (core + VM + one genome image, no C/C++ library) and prints
#     its flash and RAM;
#   - if qemu-system-arm is installed, runs the semihosted probe on lm3s6965evb and compares
#     its trace with the host's (run_qemu.sh).
#
# Usage: targets/cortex-m3/build.sh [--enforce-limits] [--no-qemu] [--build-dir DIR]
#                                   [--host-tool PATH] [--genome FILE]
# Exits non-zero on any failure; over the size limits only with --enforce-limits.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"

flash_limit=16384
ram_limit=4096
enforce=0
qemu=auto
build="$root/build-m3"
host_tool="$root/build/devo"
genome="$root/genomes/branched.genome"

while [ $# -gt 0 ]; do
    case "$1" in
    --enforce-limits) enforce=1 ;;
    --no-qemu) qemu=no ;;
    --qemu) qemu=yes ;;
    --build-dir) build="$2"; shift ;;
    --host-tool) host_tool="$2"; shift ;;
    --genome) genome="$2"; shift ;;
    -h | --help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "cortex-m3: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done

fail() {
    echo "cortex-m3: $*" >&2
    exit 1
}

command -v arm-none-eabi-g++ > /dev/null ||
    fail "arm-none-eabi-g++ not found (apt-get install gcc-arm-none-eabi; see setup.sh)"
[ -x "$host_tool" ] ||
    fail "host devo tool '$host_tool' not found: build it first (cmake --workflow --preset default)"
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)

# ---------------------------------------------------------------- configure and build
mkdir -p "$build"
cmake -S "$here" -B "$build" "${generator[@]}" \
    -DCMAKE_TOOLCHAIN_FILE="$root/cmake/arm-none-eabi.cmake" \
    -DDEVO_HOST_TOOL="$(cd "$(dirname "$host_tool")" && pwd)/$(basename "$host_tool")" \
    -DDEVO_GENOME="$(cd "$(dirname "$genome")" && pwd)/$(basename "$genome")" \
    > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; fail "configure failed"; }
# Always relink the probes and rerun the header check, so the log shows their output.
rm -f "$build/size_probe.elf" "$build/qemu_probe.elf" "$build/header_check/header_check.ok"
cmake --build "$build" > "$build/build.log" 2>&1 || { cat "$build/build.log" >&2; fail "build failed"; }
if grep -q "warning:" "$build/build.log"; then
    grep "warning:" "$build/build.log" | sort -u >&2
fi

# ---------------------------------------------------------------- the header check
[ -f "$build/header_check/header_check.ok" ] || fail "the negative header check did not run"
refused=$(grep -c "refused (good)" "$build/build.log" || true)
allowed=$(grep -c "compiles (allowed)" "$build/build.log" || true)
[ "$refused" -gt 0 ] && [ "$allowed" -gt 0 ] || fail "the negative header check printed nothing"
echo "cortex-m3: header check: $refused host headers refused, $allowed freestanding headers compile"

# ---------------------------------------------------------------- sizes
elf="$build/size_probe.elf"
map="$build/size_probe.map"
section() { # the size of one output section, 0 if absent
    arm-none-eabi-size -A "$elf" | awk -v s="$1" '$1 == s { print $2; found = 1 } END { if (!found) print 0 }'
}
text=$(section .text)
exidx=$(section .ARM.exidx)
init=$(section .init_array)
data=$(section .data)
bss=$(section .bss)
stack=$(section .stack)
flash=$((text + exidx + init + data))
ram=$((data + bss))

echo "cortex-m3: arm-none-eabi-size $(basename "$elf"):"
arm-none-eabi-size "$elf" | sed 's/^/    /'
echo "cortex-m3: sections: text $text (+ exidx $exidx, init_array $init), data $data, bss $bss, stack $stack (reserved)"
echo "cortex-m3: ld --print-memory-usage (RAM includes the stack):"
awk '/Linking.*size_probe\.elf/ { mine = 1 } mine && /^Memory region/ { n = 3; mine = 0 }
     n > 0 { print "    " $0; n-- }' "$build/build.log"

# Per component, from the linker map (input sections kept after --gc-sections). Link-time
# optimisation merges the core, the VM, the verifier and the probe into one unit, so they are
# one line here; `nm` below still names the largest functions.
echo "cortex-m3: flash / ram by component (core, VM, verifier and probe are one LTO unit):"
awk '
    /^Linker script and memory map/ { in_map = 1; next }
    !in_map { next }
    /^\.[A-Za-z_.]+/ { out = $1; next } # an output section
    {
        line = $0
        if (pending != "") { line = pending " " line; pending = "" }
        n = split(line, f, " ")
        if (n == 1 && f[1] ~ /^\./) { pending = f[1]; next }
        if (n < 4 || f[2] !~ /^0x/ || f[3] !~ /^0x/) next
        obj = f[4]
        size = strtonum_hex(f[3])
        if (size == 0) next
        if (obj ~ /libdevo_core_m3\.a\(agent/) part = "core: agent.cpp"
        else if (obj ~ /libdevo_core_m3\.a\(vm/) part = "core: vm.cpp"
        else if (obj ~ /libdevo_core_m3\.a\(verifier/) part = "core: verifier.cpp"
        else if (obj ~ /genome_image/) part = "genome image"
        else if (obj ~ /libgcc/) part = "libgcc (64-bit division)"
        else if (obj ~ /runtime_support|startup/) part = "start-up, memcpy/memset"
        else part = "core + VM + verifier + probe"
        if (out == ".text" || out == ".ARM.exidx" || out == ".init_array") flash_of[part] += size
        else if (out == ".data") { flash_of[part] += size; ram_of[part] += size }
        else if (out == ".bss") ram_of[part] += size
        parts[part] = 1
    }
    function strtonum_hex(s,    i, c, v) {
        v = 0; s = tolower(substr(s, 3))
        for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
        return v
    }
    END { for (p in parts) printf "    %-28s flash %6d   ram %6d\n", p, flash_of[p], ram_of[p] }
' "$map" | sort

symbol_size() { # size of a symbol (demangled name) in the probe, 0 if absent
    arm-none-eabi-nm -S -C "$elf" | awk -v s="$1" '{ name = $4; for (i = 5; i <= NF; i++) name = name " " $i } name == s { print strtonum_hex($2); found = 1 }
        function strtonum_hex(h,    i, v) { v = 0; h = tolower(h); for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1; return v }
        END { if (!found) print 0 }'
}
agent_bytes=$(symbol_size devo_probe::agent)
program_bytes=$(symbol_size devo_probe::program)
echo "cortex-m3: sizeof(Agent) = $agent_bytes, sizeof(Program) = $program_bytes (from nm)"
echo "cortex-m3: largest symbols (nm --size-sort):"
arm-none-eabi-nm -S --size-sort -C "$elf" | tail -12 | tac | awk '{ name = $4; for (i = 5; i <= NF; i++) name = name " " $i
        v = 0; h = tolower($2); for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
        printf "    %6d %s %s\n", v, ($3 ~ /[bBdD]/ ? "ram  " : "flash"), name }'
# -fstack-usage writes .su files only where code is generated: with -flto that is the link,
# which writes none, so older files would only mislead. The QEMU run below measures the stack.
fresh_su=$(find "$build/CMakeFiles/devo_core_m3.dir" -name '*.su' -newer "$elf")
if [ -n "$fresh_su" ]; then
    echo "cortex-m3: largest stack frames of the core (-fstack-usage):"
    cat $fresh_su | sort -t$'\t' -k2 -n | tail -4 |
        awk -F'\t' '{ f = $1; sub(/^[^:]*:[0-9]+:[0-9]+:/, "", f); printf "    %5d bytes  %s\n", $2, f }'
else
    echo "cortex-m3: no per-function stack frames with -flto (the QEMU run measures the stack)"
fi

# ---------------------------------------------------------------- QEMU
if [ "$qemu" = yes ] || { [ "$qemu" = auto ] && command -v qemu-system-arm > /dev/null; }; then
    "$here/run_qemu.sh" "$build" || fail "the QEMU run failed"
else
    echo "cortex-m3: qemu-system-arm not installed: emulated run skipped"
fi

# ---------------------------------------------------------------- verdict
name=$(basename "$genome" .genome)
echo "cortex-m3: core+vm+$name: flash $flash bytes, ram $ram bytes (limits $flash_limit / $ram_limit)"
if [ "$flash" -gt "$flash_limit" ] || [ "$ram" -gt "$ram_limit" ]; then
    if [ "$enforce" -eq 1 ]; then
        fail "over the size limits"
    fi
    echo "cortex-m3: over the size limits (not enforced; pass --enforce-limits to fail)"
fi
