#!/usr/bin/env bash
# The README's two set-up commands on a new machine: a minimal Debian 12 root (debootstrap, variant minbase: no
# compiler, no git, no Python, nothing a developer installed by hand), a clean clone of this repository's HEAD in
# it, and each command run there as root in a root of its own. Prints each command's time and result, and demo.sh's
# time from the end of its package installation to report.html. Run it before resolving an issue that changes the
# dependencies (README, "Contributing").
#
#   scripts/fresh-machine-check.sh                 both commands: ./scripts/demo.sh, then ./scripts/test.sh
#   scripts/fresh-machine-check.sh demo            only one of them (demo or test)
#   VSNAV_FRESH_DIR=DIR scripts/fresh-machine-check.sh    where the roots and logs go (default build/fresh-machine)
#   VSNAV_FRESH_MIRROR=URL                         the Debian mirror (default http://deb.debian.org/debian)
#
# Needs root (debootstrap, chroot and mounts; debootstrap is installed when missing) and the network to the
# Debian mirror. Uncommitted changes are not checked: the clone is of HEAD. The base root is made once and kept in
# DIR/base; each command gets a fresh copy of it, so neither finds what the other installed. Each command's whole
# output goes to DIR/<command>.log. Exit status 0 when both pass, 1 when one fails, 2 on bad usage.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${VSNAV_FRESH_DIR:-$repo/build/fresh-machine}
mirror=${VSNAV_FRESH_MIRROR:-http://deb.debian.org/debian}

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
commands=(demo test)
case "${1:-}" in
  -h | --help) usage; exit 0 ;;
  "") ;;
  demo | test) commands=("$1") ;;
  *) echo "fresh-machine-check: unknown argument '$1' (expected demo, test or nothing for both)" >&2; exit 2 ;;
esac
if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-machine-check: needs root (debootstrap, chroot, mount)" >&2
  exit 2
fi
mkdir -p "$work"
if ! command -v debootstrap >/dev/null 2>&1; then
  echo "== installing debootstrap"
  { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap; } \
    >"$work/debootstrap-install.log" 2>&1 ||
    { echo "fresh-machine-check: could not install debootstrap, see $work/debootstrap-install.log" >&2; exit 1; }
fi

# minutes LABEL SECONDS: "LABEL 7 min 12 s".
minutes() { printf '%s %d min %02d s' "$1" $(($2 / 60)) $(($2 % 60)); }

# clear_root DIR: removes a root left by an earlier run, first unmounting what is mounted in it (a run stopped by
# SIGKILL leaves the bind mount of /dev there), and never crossing into another file system.
clear_root() {
  local mount_point
  awk -v root="$(realpath -m "$1")" '$2 == root || index($2, root "/") == 1 { print $2 }' /proc/mounts | sort -r |
    while read -r mount_point; do umount -l "$mount_point"; done
  rm -rf --one-file-system "$1"
}

base=$work/base
if [ ! -f "$base/.vsnav-base-complete" ]; then
  echo "== debootstrap --variant=minbase bookworm $base ($mirror)"
  clear_root "$base"
  started=$SECONDS
  debootstrap --variant=minbase bookworm "$base" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { echo "fresh-machine-check: debootstrap failed, see $work/debootstrap.log" >&2; exit 1; }
  # A Debian 12 machine's package sources: the release, its updates and its security updates.
  rm -f "$base/etc/apt/sources.list"
  cat >"$base/etc/apt/sources.list.d/debian.sources" <<SOURCES
Types: deb
URIs: $mirror
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://deb.debian.org/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
  touch "$base/.vsnav-base-complete"
  echo "== $(minutes 'base root made in' $((SECONDS - started)))"
fi

mounted=()
unmount_all() {
  local index
  for ((index = ${#mounted[@]} - 1; index >= 0; index--)); do
    umount -l "${mounted[index]}" 2>/dev/null || true
  done
  mounted=()
}
trap unmount_all EXIT

# run_in_fresh_root NAME: a copy of the base root, a clean clone of HEAD in /root/vsnav, ./scripts/NAME.sh there.
run_in_fresh_root() {
  local name=$1 root=$work/$1-root log=$work/$1.log
  clear_root "$root"
  cp -a "$base" "$root"
  git clone -q --no-local "$repo" "$root/root/vsnav"
  # A machine's name and name servers, as a new machine has them (the mirror is reached by name).
  cp -L /etc/resolv.conf /etc/hosts /etc/hostname "$root/etc/" 2>/dev/null || cp -L /etc/resolv.conf "$root/etc/"
  mount -t proc proc "$root/proc" && mounted+=("$root/proc")
  mount -t sysfs sysfs "$root/sys" && mounted+=("$root/sys")
  mount --bind /dev "$root/dev" && mounted+=("$root/dev")
  mount --bind /dev/pts "$root/dev/pts" && mounted+=("$root/dev/pts")
  mount -t tmpfs tmpfs "$root/dev/shm" && mounted+=("$root/dev/shm")
  echo "== $name: ./scripts/$name.sh in a fresh root, clone of $(git -C "$repo" rev-parse --short HEAD) (log: $log)"
  local started=$SECONDS status=0
  env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 TERM=dumb \
    chroot "$root" /bin/bash -c "cd /root/vsnav && ./scripts/$name.sh" >"$log" 2>&1 || status=$?
  local took=$((SECONDS - started))
  unmount_all
  local verdict="passed"
  [ "$status" -eq 0 ] || verdict="FAILED (exit $status; the end of $log below)"
  echo "== $name: $verdict, $(minutes 'in' "$took")"
  grep -E '^== (stage|report)' "$log" | sed 's/^/   /' || true
  if [ "$status" -ne 0 ]; then
    tail -n 30 "$log" | sed 's/^/   | /'
  fi
  return "$status"
}

overall=0
for name in "${commands[@]}"; do
  run_in_fresh_root "$name" || overall=1
done
exit "$overall"
