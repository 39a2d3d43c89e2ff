#!/usr/bin/env bash
# Refuses an #include that points up a layer (docs/architecture.md, design invariants). Layers,
# bottom to top; a file may include its own layer's folder and any folder below it:
#   0 runtime/core   the freestanding agent core
#   1 support        host support: source files, diagnostics, suggestions
#   2 compiler | runtime/sim   side by side: neither includes the other
#   3 experiment     experiment files, binding, runs, checks, outputs, the test runner
#   4 harness        helpers shared by tests and benchmarks
#   5 targets | bench | tests   what a user builds, and what measures and tests it: targets
#                    include no test or benchmark, bench no test; tests may include anything
# Usage: tests/check-layers.sh [REPO]   (exit 1 and one line per bad include)
set -euo pipefail
repo="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$repo"

# layer FOLDER: the layer of a path's top folder (runtime/* counts two levels), or nothing.
layer_of() {
    case "$1" in
    runtime/core/*) echo "0 core" ;;
    support/*) echo "1 support" ;;
    compiler/*) echo "2 compiler" ;;
    runtime/sim/*) echo "2 sim" ;;
    experiment/*) echo "3 experiment" ;;
    harness/*) echo "4 harness" ;;
    targets/*) echo "5 targets" ;;
    bench/*) echo "5 bench" ;;
    tests/*) echo "6 tests" ;;
    *) echo "" ;;
    esac
}

mapfile -t files < <(find runtime support compiler experiment harness targets bench tests \
    -type f \( -name '*.cpp' -o -name '*.h' -o -name '*.c' \) 2> /dev/null | sort)
bad=0
checked=0
for file in "${files[@]}"; do
    from="$(layer_of "$file")"
    [ -n "$from" ] || continue
    read -r from_level from_name <<< "$from"
    while IFS=: read -r line include; do
        to="$(layer_of "$include")"
        [ -n "$to" ] || continue # a system header, or one beside the file
        read -r to_level to_name <<< "$to"
        checked=$((checked + 1))
        # Up a layer, or sideways (compiler <-> sim, targets <-> bench), is refused.
        if [ "$to_name" != "$from_name" ] && [ "$to_level" -ge "$from_level" ]; then
            echo "$file:$line: includes \"$include\": $from_name (layer $from_level) may not include $to_name (layer $to_level)"
            bad=$((bad + 1))
        fi
    done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" \
        | sed -E 's/^([0-9]+):[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*)".*/\1:\2/')
done
if [ "$bad" -ne 0 ]; then
    echo "check-layers: $bad include(s) point up a layer" >&2
    exit 1
fi
echo "check-layers: ${#files[@]} files, $checked includes of ours, none points up a layer"
