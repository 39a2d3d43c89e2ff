#!/usr/bin/env bash
# Proves the README's two commands on a fresh Debian 12 machine (design invariant 8).
#
# Bootstraps a minimal Debian 12 root (debootstrap --variant=minbase, from this machine's own apt
# sources), copies it once, clones the commit under test into each copy, and runs there the two
# commands exactly as the README writes them (read from the README's first two sh blocks):
#   - command 1 (install, build, run the main job) as a user with sudo; before that, in the same
#     root, setup.sh's refusals: the user without root or sudo, and root without a network;
#   - command 2 (install, build, the whole test suite) as root, in the other copy.
# Each step's output goes to a log in the work directory; a failing step prints its tail.
# Mounts (proc, devpts, /dev/shm) are undone on every exit path, then the work directory removed.
#
# Usage (as root): tests/fresh-machine.sh [--keep] [--work DIR] [COMMIT]
#   COMMIT   the commit to clone (default HEAD of this checkout)
#   --work   where to build the roots (default /var/tmp/devo-fresh-machine.PID; needs ~6 GB)
#   --keep   keep the work directory (the roots and logs) afterwards
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"
work="/var/tmp/devo-fresh-machine.$$"
keep=0
commit_arg=HEAD
suite=bookworm

usage() {
    echo "fresh-machine: $*" >&2
    exit 2
}
while [ $# -gt 0 ]; do
    case "$1" in
    --keep) keep=1 ;;
    --work) [ $# -ge 2 ] || usage "--work needs a directory"; work="$2"; shift ;;
    -h | --help) sed -n '2,17p' "$0"; exit 0 ;;
    -*) usage "unknown option $1" ;;
    *) commit_arg="$1" ;;
    esac
    shift
done

[ "$(id -u)" -eq 0 ] || usage "must run as root (it bootstraps and chroots into a Debian root)"
for tool in debootstrap chroot unshare git findmnt; do
    command -v "$tool" > /dev/null || usage "needs $tool (./setup.sh --dev installs it)"
done
commit="$(git -C "$repo" rev-parse --verify "$commit_arg^{commit}")" || usage "no commit $commit_arg"
[ ! -e "$work" ] || usage "$work exists; remove it or name another with --work"

# The README's two commands: the first two ```sh blocks, one line each.
mapfile -t commands < <(awk '/^```sh$/ {inside = 1; lines = 0; next}
                              inside && /^```$/ {inside = 0; if (++blocks == 2) exit; next}
                              inside {print; if (++lines > 1) {print "MULTI"; exit}}' "$repo/README.md")
[ ${#commands[@]} -eq 2 ] && [ "${commands[1]}" != MULTI ] \
    || usage "README.md must open with two sh blocks of one command each (found: ${commands[*]-none})"
command_run="${commands[0]}"
command_test="${commands[1]}"

# This machine's Debian archive, for debootstrap (the first URI serving the suite).
mirror="$(awk -v suite="$suite" '
    /^URIs:/ {uri = $2} /^Suites:/ {for (i = 2; i <= NF; i++) if ($i == suite && uri) {print uri; exit}}
    /^deb / {for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) {if ($(i + 1) == suite) {print $i; exit}}}
    ' /etc/apt/sources.list.d/*.sources /etc/apt/sources.list 2> /dev/null || true)"
[ -n "$mirror" ] || usage "no apt source for $suite in /etc/apt (sources.list or sources.list.d/*.sources)"

mounts=()
cleanup() {
    local status=$? i
    for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
        umount "${mounts[i]}" 2> /dev/null || umount -l "${mounts[i]}" 2> /dev/null || true
    done
    if [ "$keep" -eq 1 ]; then
        echo "fresh-machine: kept $work"
    elif findmnt -rn -o TARGET | grep -q "^$work"; then
        echo "fresh-machine: something is still mounted under $work; not removing it" >&2
        status=1
    else
        rm -rf "$work"
    fi
    exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

started=$SECONDS
elapsed() { printf '%dm%02ds' $(((SECONDS - $1) / 60)) $(((SECONDS - $1) % 60)); }

# step NAME LOG COMMAND...: runs COMMAND with its output in LOG; on failure, the log's tail.
step() {
    local name="$1" log="$2" t0=$SECONDS
    shift 2
    echo "fresh-machine: $name ..."
    if "$@" > "$log" 2>&1; then
        echo "fresh-machine: $name: ok ($(elapsed $t0))"
    else
        local status=$?
        tail -n 60 "$log" >&2
        echo "fresh-machine: $name: FAILED (exit $status, $(elapsed $t0); whole log $log)" >&2
        return 1
    fi
}

# expect_refusal NAME LOG TEXT COMMAND...: COMMAND must exit 1 and its last line must hold TEXT.
expect_refusal() {
    local name="$1" log="$2" text="$3" status=0
    shift 3
    "$@" > "$log" 2>&1 || status=$?
    if [ "$status" -eq 1 ] && tail -n 1 "$log" | grep -q -- "$text"; then
        echo "fresh-machine: $name: refused as it should: $(tail -n 1 "$log")"
    else
        tail -n 20 "$log" >&2
        echo "fresh-machine: $name: expected exit 1 and '$text', got exit $status" >&2
        return 1
    fi
}

mount_root() {
    local root="$1"
    mkdir -p "$root/dev/pts" "$root/dev/shm"
    mount -t proc proc "$root/proc"
    mounts+=("$root/proc")
    mount -t devpts -o newinstance,ptmxmode=0666 devpts "$root/dev/pts"
    mounts+=("$root/dev/pts")
    mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
    mounts+=("$root/dev/shm")
}

# in_root ROOT USER DIR COMMAND: COMMAND in a login shell of USER in DIR, with a clean environment.
in_root() {
    local root="$1" user="$2" dir="$3" command="$4" home
    home="$(awk -F: -v user="$user" '$1 == user {print $6}' "$root/etc/passwd")"
    chroot "$root" /usr/sbin/runuser -u "$user" -- /usr/bin/env -i TERM=dumb HOME="$home" \
        USER="$user" LOGNAME="$user" /bin/bash -lc "cd '$dir' && $command"
}

clone_into() {
    local root="$1" dir="$2" owner="$3"
    git clone -q --no-checkout --no-hardlinks "$repo" "$root$dir"
    git -C "$root$dir" checkout -q --detach "$commit"
    chroot "$root" chown -R "$owner" "$dir"
}

mkdir -p "$work"
logs="$work/logs"
mkdir -p "$logs"
echo "fresh-machine: commit $(git -C "$repo" log -1 --format='%h %s' "$commit")"
echo "fresh-machine: command 1: $command_run"
echo "fresh-machine: command 2: $command_test"

base="$work/base"
step "debootstrap --variant=minbase $suite from $mirror" "$logs/debootstrap.log" \
    debootstrap --variant=minbase "$suite" "$base" "$mirror"
# The root's apt uses the same archives as this machine (updates and security included).
rm -f "$base/etc/apt/sources.list"
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && grep -q "$suite" "$f" && install -D -m 644 "$f" "$base$f"
done
cp /etc/resolv.conf "$base/etc/resolv.conf"
user_root="$work/user"
step "copy the fresh root" "$logs/copy.log" cp -a "$base" "$user_root"
root_root="$base"

# Command 1, as a user: first what setup.sh must refuse, then the command with sudo.
chroot "$user_root" useradd -m -s /bin/bash researcher
clone_into "$user_root" /home/researcher/devo researcher:researcher
mount_root "$user_root"
expect_refusal "setup.sh as a user without root or sudo" "$logs/refusal-no-sudo.log" \
    "neither root nor have sudo" in_root "$user_root" researcher /home/researcher/devo ./setup.sh
expect_refusal "setup.sh as root without a network" "$logs/refusal-no-network.log" \
    "cannot be reached" unshare -n chroot "$user_root" /bin/bash -c 'cd /home/researcher/devo && ./setup.sh'
step "install sudo for the user (as a Debian installer does)" "$logs/sudo.log" \
    chroot "$user_root" /bin/bash -c 'apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q sudo &&
        echo "researcher ALL=(ALL) NOPASSWD: ALL" > /etc/sudoers.d/researcher'
step "command 1 as a user with sudo" "$logs/command-1.log" \
    in_root "$user_root" researcher /home/researcher/devo "$command_run"
# It built the main job alone, on the run packages alone, and wrote the run's outputs.
out="$user_root/home/researcher/devo/devo-out"
for f in branched-13-seed1.json branched-13-seed1.svg branched-13-seed1.trace.jsonl; do
    [ -s "$out/$f" ] || { echo "fresh-machine: command 1 did not write devo-out/$f" >&2; exit 1; }
done
[ ! -e "$user_root/home/researcher/devo/build/tests" ] \
    || { echo "fresh-machine: command 1 built the tests too" >&2; exit 1; }
for p in libgtest-dev clang-14 gcc-arm-none-eabi qemu-system-arm clang-format; do
    ! chroot "$user_root" dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q 'ok installed' \
        || { echo "fresh-machine: command 1 installed $p, which only --dev needs" >&2; exit 1; }
done
grep -E '^(  (pass|FAIL) |[^ ]+ seed [0-9]+: )' "$logs/command-1.log" | sed 's/^/    /'

# Command 2, as root, in the other fresh root.
clone_into "$root_root" /root/devo root:root
mount_root "$root_root"
step "command 2 as root" "$logs/command-2.log" in_root "$root_root" root /root/devo "$command_test"
grep -E 'tests passed|tests failed' "$logs/command-2.log" | sed 's/^/    /'

for n in 1 2; do
    echo "fresh-machine: command $n downloaded: $(grep -h '^Need to get' "$logs/command-$n.log" | tr '\n' ' ')"
done
echo "fresh-machine: both README commands pass on a fresh Debian 12 root ($(elapsed $started) in all)"
