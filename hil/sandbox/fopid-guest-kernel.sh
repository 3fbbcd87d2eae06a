#!/usr/bin/env bash
# fopid-guest-kernel: the Linux kernel that the sandbox's QEMU backend boots.
#
#   fopid-guest-kernel dir       print the kernel directory (exit 1 when it is not prepared)
#   fopid-guest-kernel install   fetch Debian's kernel package with apt and prepare the directory
#   fopid-guest-kernel check     exit 0 when the directory is complete, else say what is missing
#
# Which kernel: Debian 12's generic `linux-image-amd64` (the version its meta-package depends on).
# It is the smallest Debian 12 amd64 image whose configuration has CAN, CAN_RAW, CAN_DEV,
# CAN_VCAN, NET_9P, NET_9P_VIRTIO, 9P_FS and OVERLAY_FS; all of them are modules there. The
# `-cloud` image has none of the CAN options, and `-rt` is the generic one with PREEMPT_RT.
#
# Fetched and unpacked, not installed: installing it costs about 400 MB, pulls in
# initramfs-tools, builds an initramfs for the host and runs the boot-loader hooks, all for a
# kernel the host never boots. `apt-get download` works without root, and the directory keeps
# only what the guest needs (about 70 MB): the uncompressed vmlinux (QEMU boots it through PVH,
# which saves the guest about 3 s of XZ decompression under TCG) and the modules that 9p, the
# overlay and vcan need, in dependency order as modprobe computes it from the package's tree.
#
# Directory (FOPID_QEMU_KERNEL_DIR overrides): /var/cache/fopid-avr/guest-kernel for root, else
# ${XDG_CACHE_HOME:-~/.cache}/fopid-avr/guest-kernel. Contents:
#   VERSION             kernel release and Debian package version
#   vmlinux             the uncompressed kernel (ELF)
#   boot-modules.cpio   newc archive: /modules/*.ko and /modules/order (virtio, 9p, overlay),
#                       appended by the sandbox to the build's initramfs
#   can/order, can/*.ko the CAN modules, loaded by the guest init from the host's files
set -euo pipefail

prog=fopid-guest-kernel
die() { echo "$prog: error: $*" >&2; exit "${2:-1}"; }

kernel_dir() {
  if [ -n "${FOPID_QEMU_KERNEL_DIR:-}" ]; then
    printf '%s\n' "$FOPID_QEMU_KERNEL_DIR"
  elif [ "$(id -u)" -eq 0 ]; then
    printf '%s\n' /var/cache/fopid-avr/guest-kernel
  else
    printf '%s\n' "${XDG_CACHE_HOME:-$HOME/.cache}/fopid-avr/guest-kernel"
  fi
}

# Modules the guest loads before it can reach the host's files, and those vcan needs.
boot_targets="virtio_pci 9pnet_virtio 9p overlay"
can_targets="can_raw vcan"

check() {
  local d missing=()
  d=$(kernel_dir)
  local f
  for f in VERSION vmlinux boot-modules.cpio can/order; do
    [ -s "$d/$f" ] || missing+=("$d/$f")
  done
  if [ -s "$d/can/order" ]; then
    while IFS= read -r f; do [ -s "$d/can/$f" ] || missing+=("$d/can/$f"); done <"$d/can/order"
  fi
  if [ ${#missing[@]} -gt 0 ]; then
    echo "$prog: guest kernel not prepared (run '$prog install' or scripts/test.sh); missing: ${missing[*]}" >&2
    return 1
  fi
  return 0
}

# Module files in load order for the given module names, relative to the tree's root.
module_order() {  # ROOT RELEASE NAMES...
  local root=$1 rel=$2
  shift 2
  local name
  for name in "$@"; do
    modprobe -d "$root" -S "$rel" --show-depends "$name" | awk '$1 == "insmod" { print $2 }'
  done | awk '!seen[$0]++'
}

install_kernel() {
  local d
  d=$(kernel_dir)
  for t in apt-cache apt-get dpkg-deb depmod modprobe cpio xz; do
    command -v "$t" >/dev/null 2>&1 || die "'$t' is needed to prepare the guest kernel (Debian packages apt, dpkg, kmod, cpio, xz-utils)"
  done
  local pkg
  pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '$1 == "Depends:" && $2 ~ /^linux-image-[0-9].*-amd64$/ { print $2; exit }')
  [ -n "$pkg" ] || die "apt does not know linux-image-amd64 (run 'apt-get update' first)"
  local rel=${pkg#linux-image-}
  local ver
  ver=$(apt-cache policy "$pkg" | awk '$1 == "Candidate:" { print $2 }')
  if check 2>/dev/null && grep -qx "$rel $ver" "$d/VERSION"; then
    return 0
  fi
  echo "$prog: preparing $pkg $ver in $d"
  local work
  work=$(mktemp -d "${TMPDIR:-/tmp}/fopid-guest-kernel.XXXXXX")
  # shellcheck disable=SC2064
  trap "rm -rf '$work'" EXIT
  (cd "$work" && apt-get download -q "$pkg=$ver" >/dev/null 2>"$work/download.err") \
    || die "apt-get download $pkg=$ver failed: $(tail -n 3 "$work/download.err")"
  mkdir -p "$work/root"
  dpkg-deb --fsys-tarfile "$work"/*.deb | tar -x -C "$work/root" ./boot ./lib/modules
  local tree="$work/root/lib/modules/$rel"
  [ -d "$tree" ] || die "the package has no module tree for $rel"
  # The package ships no modules.dep: depmod builds it so modprobe can order the modules.
  depmod -b "$work/root" "$rel"

  local stage="$work/stage"
  mkdir -p "$stage/initrd/modules" "$stage/can"
  # The bzImage wraps an XZ stream (CONFIG_KERNEL_XZ): the first one after the setup code is
  # the kernel. --single-stream stops at its end and ignores what follows.
  local bz="$work/root/boot/vmlinuz-$rel" off
  off=$(LC_ALL=C grep -obUaP -m1 '\xfd7zXZ\x00' "$bz" | head -n 1 | cut -d: -f1)
  [ -n "$off" ] || die "no XZ stream in $bz"
  # (xz stops reading at the stream's end: a pipe from tail would end in SIGPIPE.)
  xz -dc --single-stream < <(tail -c +"$((off + 1))" "$bz") >"$stage/vmlinux"
  [ "$(head -c 4 "$stage/vmlinux" | od -An -c | tr -d ' ')" = '177ELF' ] || die "the unpacked kernel is not an ELF file"

  local f
  : >"$stage/initrd/modules/order"
  while IFS= read -r f; do
    cp "$f" "$stage/initrd/modules/"
    basename "$f" >>"$stage/initrd/modules/order"
  done < <(module_order "$work/root" "$rel" $boot_targets)
  : >"$stage/can/order"
  while IFS= read -r f; do
    cp "$f" "$stage/can/"
    basename "$f" >>"$stage/can/order"
  done < <(module_order "$work/root" "$rel" $can_targets)
  (cd "$stage/initrd" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc -R 0:0 --quiet) >"$stage/boot-modules.cpio"
  echo "$rel $ver" >"$stage/VERSION"

  # Replace the directory as a whole, so a sandbox never sees a half-prepared kernel.
  mkdir -p "$(dirname "$d")"
  local new="$d.new.$$"
  rm -rf "$new"
  mkdir -p "$new"
  mv "$stage/vmlinux" "$stage/boot-modules.cpio" "$stage/VERSION" "$stage/can" "$new/"
  rm -rf "$d.old.$$"
  [ -e "$d" ] && mv "$d" "$d.old.$$"
  mv "$new" "$d"
  rm -rf "$d.old.$$"
  echo "$prog: $(cat "$d/VERSION") ready: $(wc -l <"$d/can/order") CAN modules, $(cpio -t --quiet <"$d/boot-modules.cpio" | grep -c '\.ko$') boot modules"
}

case "${1:-}" in
  dir) d=$(kernel_dir); printf '%s\n' "$d"; check 2>/dev/null ;;
  check) check ;;
  install) install_kernel ;;
  -h|--help) sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//' ;;
  *) die "usage: $prog dir|check|install (see --help)" 2 ;;
esac
