#!/usr/bin/env bash
# fopid-vcan-sandbox: runs a command script with a working virtual CAN interface.
#
#   fopid-vcan-sandbox --results DIR [--mode auto|host|uml|qemu] [--timeout S] SCRIPT
#
# SCRIPT is a POSIX sh script (one command a line, `set -e` semantics are the script's own
# choice). It runs with these variables set:
#   FOPID_CAN_IFACE    the vcan interface to use (vcan0 in the UML guest)
#   FOPID_RESULTS_DIR  DIR, the only place the script should write to
#   FOPID_SANDBOX      "host", "uml" or "qemu": the backend that runs it
# Its stdout and stderr end up in DIR/sandbox/stdout.txt and DIR/sandbox/stderr.txt and are
# copied to this script's stdout/stderr afterwards. The exit code of SCRIPT is the exit code of
# this command; sandbox failures (no vcan, UML does not boot, guest hangs) exit with 90..99 and
# a message on stderr that names the problem:
#   90 usage error         93 CAN modules or vcan0 failed inside the guest
#   91 no way to get vcan  94 guest timed out
#   92 guest did not boot  95 guest booted but did not report an exit code
#
# Backends, tried in this order by --mode auto (the default; FOPID_SANDBOX_MODE sets another):
#   host  a uniquely named vcan on the host, where the kernel has vcan and we may create links
#         (CAP_NET_ADMIN); removed afterwards.
#   uml   Debian's User-Mode Linux kernel as an ordinary process (no root, no KVM), the host's
#         files as its root (hostfs), can, can-raw, can-dev and vcan from the UML module tree.
#         auto passes it over where fopid-xsave-probe says the CPU's XSAVE area is larger than
#         the 2 696-byte buffer UML 6.1 hands the host (AMX hosts): it would panic at boot
#         (asked for by name it is tried anyway, after a warning). A UML that still fails to
#         boot (exit 92, no part of the script ran) falls through to qemu.
#   qemu  Debian's generic amd64 kernel (fopid-guest-kernel) in qemu-system-x86_64, one vCPU,
#         KVM only where /dev/kvm is read-write and kvm_intel or kvm_amd is loaded (a /dev/kvm
#         without them is a software implementation that cannot run a guest), TCG otherwise.
#         The initramfs is the build's fopid-guest-boot plus the kernel's virtio, 9p and
#         overlay modules; the host's root is shared read-only over virtio-9p under an overlay
#         in guest RAM, DIR read-write at its own path.
# The build machines' and CI's kernels have no CAN at all (socket(AF_CAN) fails), so one of the
# guests is the usual way. There is no skip: with no working backend the command fails with
# exit code 91 and one line per backend saying why it could not be used.
# The chosen backend and why each earlier one was passed over go to stderr (one line starting
# "fopid-vcan-sandbox: backend") and to timing.env (backend=, passed_over_<name>=).
#
# Environment: FOPID_UML_KERNEL, FOPID_UML_MODULES, FOPID_UML_MEM (256M), FOPID_GUEST_INIT,
# FOPID_UML_XSAVE_LIMIT (bytes, 2696), FOPID_QEMU (qemu-system-x86_64), FOPID_QEMU_KERNEL_DIR,
# FOPID_QEMU_MEM (256M), FOPID_QEMU_ACCEL (auto, kvm or tcg), FOPID_QEMU_APPEND (more kernel
# options, e.g. initcall_debug to see where the boot's time goes).
#
# Timing (DIR/sandbox/timing.env): t_start, t_guest_init, t_vcan_up, t_script_end, t_end
# (seconds since the epoch, on the host's clock: UML shares it; a QEMU guest reports each
# moment on its console and the host times the line), for boot-to-test figures.
set -uo pipefail

prog=fopid-vcan-sandbox
die() { local code=$1; shift; echo "$prog: error: $*" >&2; exit "$code"; }

results=""
mode=${FOPID_SANDBOX_MODE:-auto}
timeout_s=${FOPID_SANDBOX_TIMEOUT_S:-120}
uml_kernel=${FOPID_UML_KERNEL:-/usr/bin/linux.uml}
uml_modules=${FOPID_UML_MODULES:-/usr/lib/uml/modules}
uml_mem=${FOPID_UML_MEM:-256M}
uml_xsave_limit=${FOPID_UML_XSAVE_LIMIT:-2696}
here=$(cd "$(dirname "$0")" && pwd)
# The sandbox's own helpers: beside it in a build tree, in PREFIX/libexec/fopid-avr when installed.
helpers=$here
[ -e "$here/fopid-guest-initramfs.cpio" ] || [ ! -d "$here/../libexec/fopid-avr" ] || helpers=$(cd "$here/../libexec/fopid-avr" && pwd)
guest_init=${FOPID_GUEST_INIT:-$helpers/fopid-guest-init}
xsave_probe=$helpers/fopid-xsave-probe
qemu=${FOPID_QEMU:-qemu-system-x86_64}
qemu_mem=${FOPID_QEMU_MEM:-256M}
qemu_accel=${FOPID_QEMU_ACCEL:-auto}
qemu_append=${FOPID_QEMU_APPEND:-}
guest_initramfs=$helpers/fopid-guest-initramfs.cpio
script=""

while [ $# -gt 0 ]; do
  case "$1" in
    --results) [ $# -ge 2 ] || die 90 "--results needs a directory"; results=$2; shift 2 ;;
    --mode) [ $# -ge 2 ] || die 90 "--mode needs auto, host, uml or qemu"; mode=$2; shift 2 ;;
    --timeout) [ $# -ge 2 ] || die 90 "--timeout needs seconds"; timeout_s=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -uo pipefail/p' "$0" | sed -n '/^#/p' | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    -*) die 90 "unknown option '$1' (see --help)" ;;
    *) [ -z "$script" ] || die 90 "only one SCRIPT may be given ('$1' is extra)"; script=$1; shift ;;
  esac
done
[ -z "$script" ] && [ $# -ge 1 ] && { script=$1; shift; }
[ $# -eq 0 ] || die 90 "unexpected arguments: $*"
[ -n "$results" ] || die 90 "--results DIR is required"
[ -n "$script" ] || die 90 "a SCRIPT to run is required"
case "$mode" in auto|host|uml|qemu) ;; *) die 90 "--mode must be auto, host, uml or qemu, not '$mode'" ;; esac
case "$qemu_accel" in auto|kvm|tcg) ;; *) die 90 "FOPID_QEMU_ACCEL must be auto, kvm or tcg, not '$qemu_accel'" ;; esac
case "$uml_xsave_limit" in ''|*[!0-9]*) die 90 "FOPID_UML_XSAVE_LIMIT must be a whole number of bytes, not '$uml_xsave_limit'" ;; esac
[ -f "$script" ] || die 90 "script '$script' does not exist"
case "$timeout_s" in ''|*[!0-9]*) die 90 "--timeout must be a whole number of seconds, not '$timeout_s'" ;; esac

mkdir -p "$results" || die 90 "cannot create results directory '$results'"
results=$(cd "$results" && pwd)
script=$(cd "$(dirname "$script")" && pwd)/$(basename "$script")
sb="$results/sandbox"
rm -rf "$sb"
mkdir -p "$sb"
now() { date +%s.%N; }
echo "t_start=$(now)" >"$sb/timing.env"

passed_over=()  # "backend: reason", in the order tried
pass_over() {  # BACKEND REASON
  passed_over+=("$1: $2")
  printf "passed_over_%s='%s'\n" "$1" "$(printf '%s' "$2" | tr "'\n" '" ')" >>"$sb/timing.env"
}
choose() {  # BACKEND [DETAIL]
  echo "backend=$1" >>"$sb/timing.env"
  local line="$prog: backend $1${2:+ ($2)}"
  local p
  for p in "${passed_over[@]}"; do line+="; passed over $p"; done
  echo "$line" >&2
}

finish() {
  local rc=$1
  echo "t_end=$(now)" >>"$sb/timing.env"
  [ -s "$sb/stdout.txt" ] && cat "$sb/stdout.txt"
  [ -s "$sb/stderr.txt" ] && cat "$sb/stderr.txt" >&2
  exit "$rc"
}

# --- host path -------------------------------------------------------------------------------
try_host_vcan() {
  command -v ip >/dev/null 2>&1 || { echo "no 'ip' command (Debian package iproute2)" >"$sb/host-vcan.err"; return 1; }
  # IFNAMSIZ is 16: "fv" + pid keeps parallel sandboxes apart.
  local name="fv$$"
  ip link add dev "$name" type vcan 2>"$sb/host-vcan.err" || return 1
  if ! ip link set up "$name" 2>>"$sb/host-vcan.err"; then
    ip link del dev "$name" 2>/dev/null
    return 1
  fi
  host_iface=$name
  return 0
}

run_host() {
  echo "t_guest_init=$(now)" >>"$sb/timing.env"
  echo "t_vcan_up=$(now)" >>"$sb/timing.env"
  local rc=0
  FOPID_CAN_IFACE=$host_iface FOPID_RESULTS_DIR=$results FOPID_SANDBOX=host \
    timeout "$timeout_s" sh "$script" >"$sb/stdout.txt" 2>"$sb/stderr.txt" </dev/null || rc=$?
  echo "t_script_end=$(now)" >>"$sb/timing.env"
  ip link del dev "$host_iface" 2>/dev/null
  if [ "$rc" -eq 124 ]; then
    echo "$prog: error: script timed out after ${timeout_s} s (host vcan $host_iface)" >>"$sb/stderr.txt"
    rc=94
  fi
  finish "$rc"
}

# --- guests: the init script both run -------------------------------------------------------
# The environment the user's script expects, then PID 1 (fopid-guest-init): one process mounts,
# loads the modules, raises vcan0 and runs the script (a process start costs about 0.1 s in UML,
# where the shell needed nine).
write_guest_init() {  # BACKEND MODULE...
  local backend=$1
  shift
  local init="$sb/init.sh" m
  {
    echo '#!/bin/sh'
    printf "export PATH='%s'\n" "$PATH"
    printf "export HOME='%s'\n" "${HOME:-/root}"
    [ -n "${LD_LIBRARY_PATH:-}" ] && printf "export LD_LIBRARY_PATH='%s'\n" "$LD_LIBRARY_PATH"
    [ -n "${ASAN_OPTIONS:-}" ] && printf "export ASAN_OPTIONS='%s'\n" "$ASAN_OPTIONS"
    [ -n "${UBSAN_OPTIONS:-}" ] && printf "export UBSAN_OPTIONS='%s'\n" "$UBSAN_OPTIONS"
    printf "exec '%s' --backend %s --sandbox '%s' --results '%s' --script '%s' --cwd '%s' --iface vcan0" \
      "$guest_init" "$backend" "$sb" "$results" "$script" "$PWD"
    for m in "$@"; do printf " --module '%s'" "$m"; done
    echo
  } >"$init"
  chmod +x "$init"
}

# After the guest powered off: its rc file, or why there is none. Sets guest_rc.
collect_guest() {  # NAME KERNEL_EXIT BOOT_ERROR
  local backend=$1 krc=$2 boot_error=$3
  if [ -f "$sb/rc" ]; then
    guest_rc=$(cat "$sb/rc")
    if [ "$guest_rc" = 93 ] && [ -f "$sb/guest-error.txt" ]; then
      echo "$prog: error: vcan could not be provisioned in the $backend guest: $(cat "$sb/guest-error.txt")" >>"$sb/stderr.txt"
    fi
    return
  fi
  if [ "$krc" -eq 124 ] || [ "$krc" -eq 137 ]; then
    echo "$prog: error: $backend guest timed out after ${timeout_s} s (console: $sb/console.log)" >>"$sb/stderr.txt"
    guest_rc=94
    return
  fi
  if ! grep -q '^t_guest_init=' "$sb/timing.env"; then
    {
      echo "$prog: error: $backend guest did not boot (exit $krc before its init ran)${boot_error:+: $boot_error}; last console lines:"
      tail -n 5 "$sb/console.log"
    } >>"$sb/stderr.txt"
    guest_rc=92
    return
  fi
  echo "$prog: error: $backend guest booted but ended without an exit code (exit $krc; console: $sb/console.log)" >>"$sb/stderr.txt"
  guest_rc=95
}

# --- UML path --------------------------------------------------------------------------------
uml_module_tree() {  # the newest UML module tree's kernel/ folder, or nothing
  local ver
  ver=$(ls "$uml_modules" 2>/dev/null | sort -V | tail -n 1)
  [ -n "$ver" ] && echo "$uml_modules/$ver/kernel"
}
uml_unavailable() {  # prints why UML cannot be used here, or nothing
  if [ ! -x "$uml_kernel" ]; then
    echo "no User-Mode Linux kernel at '$uml_kernel' (install Debian package user-mode-linux)"; return
  fi
  local uml_modules_dir
  uml_modules_dir=$(uml_module_tree)
  if [ -z "$uml_modules_dir" ]; then echo "no UML module tree under '$uml_modules' (install Debian package user-mode-linux)"; return; fi
  local m
  for m in $uml_can_modules; do
    [ -f "$uml_modules_dir/$m" ] || { echo "UML CAN module missing: $uml_modules_dir/$m"; return; }
  done
  [ -x "$guest_init" ] || { echo "guest init '$guest_init' not found (build the fopid-guest-init target)"; return; }
  [ -x "$xsave_probe" ] || { echo "'$xsave_probe' not found (build the fopid-xsave-probe target)"; return; }
}
uml_will_panic() {  # prints why UML 6.1 will panic at boot on this CPU, or nothing
  local bytes prc=0
  bytes=$("$xsave_probe" --max-bytes "$uml_xsave_limit") || prc=$?
  if [ "$prc" -eq 1 ]; then
    echo "this CPU's XSAVE area is $bytes bytes; Debian's UML 6.1 passes a fixed 2696-byte buffer to PTRACE_SETREGSET, which the host rejects (EFAULT), and panics at boot (limit ${uml_xsave_limit} bytes)"
  elif [ "$prc" -ne 0 ]; then
    echo "fopid-xsave-probe failed (exit $prc)"
  fi
}
uml_can_modules="net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko"

run_uml() {  # sets guest_rc
  local m mods=() uml_modules_dir
  uml_modules_dir=$(uml_module_tree)
  for m in $uml_can_modules; do mods+=("$uml_modules_dir/$m"); done
  write_guest_init uml "${mods[@]}"
  rm -f "$sb/rc" "$sb/guest-error.txt" "$sb/console.log"
  mkdir -p "$sb/uml"
  # Boot time, measured on Debian's 6.1 UML kernel (initcall_debug): 2.8 s to init by default,
  # 0.5 s with these. pty_init registers 256 legacy BSD ptys (0.7 s); raid6_select_algo
  # benchmarks RAID-6 syndromes for btrfs (0.9 s); init_zswap (0.7 s) and strp_dev_init (0.3 s)
  # set up compressed swap and the kTLS/KCM stream parser. The guest uses none of them: no
  # terminals, no block devices, no swap. Unknown initcall names are ignored by the kernel.
  local fast_boot="pty.legacy_count=0 initcall_blacklist=raid6_select_algo,init_zswap,strp_dev_init"
  local krc=0
  # con0 on our own fds: the kernel log goes to console.log, nothing reads stdin.
  timeout --kill-after=5 "$timeout_s" "$uml_kernel" mem="$uml_mem" root=/dev/root rootfstype=hostfs rootflags=/ rw \
    init="$sb/init.sh" uml_dir="$sb/uml" con=null con0=fd:0,fd:1 quiet $fast_boot \
    </dev/null >"$sb/console.log" 2>&1 || krc=$?
  rm -rf "$sb/uml"
  collect_guest UML "$krc" "$(grep -m1 -o 'ptrace set fp regs failed.*' "$sb/console.log" 2>/dev/null)"
}

# --- QEMU path -------------------------------------------------------------------------------
qemu_kernel_dir=""
qemu_unavailable() {  # sets why (empty: usable) and qemu_kernel_dir
  why=""
  command -v "$qemu" >/dev/null 2>&1 || { why="'$qemu' not found (install Debian package qemu-system-x86)"; return; }
  local out
  if ! out=$("$helpers/fopid-guest-kernel" dir 2>&1); then
    why="the guest kernel is not prepared: $(printf '%s' "$out" | tail -n 1) (run '$helpers/fopid-guest-kernel install')"; return
  fi
  qemu_kernel_dir=$(printf '%s\n' "$out" | head -n 1)
  [ -f "$guest_initramfs" ] || { why="'$guest_initramfs' not found (build the fopid-guest-initramfs target)"; return; }
  [ -x "$guest_init" ] || { why="guest init '$guest_init' not found (build the fopid-guest-init target)"; return; }
  # The kernel's command line passes both paths to /init in double quotes.
  case "$results$sb" in *'"'*|*'\'*) why="the results path may not contain '\"' or '\\' for the QEMU guest"; return ;; esac
  [ ${#results} -le 900 ] || { why="the results path is longer than the guest kernel's command line allows"; return; }
}

qemu_accelerator() {
  case "$qemu_accel" in
    kvm|tcg) echo "$qemu_accel"; return ;;
  esac
  if [ -r /dev/kvm ] && [ -w /dev/kvm ] && { [ -d /sys/module/kvm_intel ] || [ -d /sys/module/kvm_amd ]; }; then
    echo kvm
  else
    echo tcg
  fi
}

run_qemu() {  # ACCEL; sets guest_rc
  local accel=$1 m mods=()
  while IFS= read -r m; do [ -n "$m" ] && mods+=("$qemu_kernel_dir/can/$m"); done <"$qemu_kernel_dir/can/order"
  write_guest_init qemu "${mods[@]}"
  rm -f "$sb/rc" "$sb/guest-error.txt" "$sb/console.log"
  # The build's /init and the kernel's boot modules: the kernel unpacks concatenated archives.
  cat "$guest_initramfs" "$qemu_kernel_dir/boot-modules.cpio" >"$sb/initrd.cpio"
  local cpu=max
  [ "$accel" = kvm ] && cpu=host
  # QEMU's option syntax doubles commas inside values.
  local q_results=${results//,/,,}
  # norandmaps: a dynamically linked program starts in 12 ms instead of 45 ms under TCG.
  # Boot time (initcall_debug under TCG): the crypto self-tests, the X.509 list for module
  # signatures (not enforced by this kernel), compressed swap, the SP800-108 KDF and
  # encrypted-key self-tests and the PS/2 probe are the largest initcalls the guest does not
  # need; leaving them out took boot-to-vcan from 3.4-4.1 s to 2.95-3.35 s on an idle 2-core
  # machine. acpi=noirq: routing each virtio-pci device's INTx through the ACPI link objects
  # runs their AML under TCG (120 ms a device); the BIOS's PCI IRQ table gives the same
  # interrupts at once (virtio_pci_driver_init 250 ms -> 8-13 ms).
  local fast_boot="cryptomgr.notests acpi=noirq initcall_blacklist=init_zswap,crypto_kdf108_init,init_encrypted,load_system_certificate_list,i8042_init"
  local append="console=ttyS0 quiet panic=-1 norandmaps $fast_boot${qemu_append:+ $qemu_append} -- \"$results\" \"$sb/init.sh\""
  local krc=0
  {
    timeout --kill-after=5 "$timeout_s" "$qemu" -machine pc -accel "$accel" -cpu "$cpu" -smp 1 -m "$qemu_mem" \
      -nodefaults -no-user-config -display none -monitor none -serial stdio -no-reboot \
      -kernel "$qemu_kernel_dir/vmlinux" -initrd "$sb/initrd.cpio" -append "$append" \
      -virtfs "local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap" \
      -virtfs "local,path=$q_results,mount_tag=results,security_model=none,multidevs=remap" \
      </dev/null 2>"$sb/qemu.err"
    echo "fopid-sandbox-qemu-exit $?"
  } | {
    # Times the guest's marks as they arrive (bash's own clock: no process per line).
    while IFS= read -r line; do
      line=${line%$'\r'}
      case "$line" in
        'fopid-sandbox-mark '*) echo "${line#fopid-sandbox-mark }=$EPOCHREALTIME" >>"$sb/timing.env" ;;
        'fopid-sandbox-qemu-exit '*) echo "${line#fopid-sandbox-qemu-exit }" >"$sb/qemu.rc"; continue ;;
      esac
      printf '%s\n' "$line" >>"$sb/console.log"
    done
  }
  krc=$(cat "$sb/qemu.rc" 2>/dev/null || echo 99)
  rm -f "$sb/qemu.rc" "$sb/initrd.cpio"
  touch "$sb/console.log"
  [ -s "$sb/qemu.err" ] && cat "$sb/qemu.err" >>"$sb/console.log"
  local boot_error
  boot_error=$(grep -m1 -o 'fopid-guest-boot: error: .*' "$sb/console.log" 2>/dev/null || true)
  [ -z "$boot_error" ] && [ -s "$sb/qemu.err" ] && boot_error="qemu: $(head -n 1 "$sb/qemu.err")"
  collect_guest QEMU "$krc" "$boot_error"
}

# --- choice ----------------------------------------------------------------------------------
host_iface=""
guest_rc=0
no_backend() {
  {
    echo "$prog: error: no way to get a vcan interface:"
    local p
    for p in "${passed_over[@]}"; do echo "  $p"; done
  } >&2
  echo "t_end=$(now)" >>"$sb/timing.env"
  exit 91
}
try_uml() {  # AUTO(0|1); 0: ran (guest_rc set); 1: passed over
  local why
  why=$(uml_unavailable)
  if [ -n "$why" ]; then pass_over uml "$why"; return 1; fi
  why=$(uml_will_panic)
  if [ -n "$why" ]; then
    # Asked for by name, UML is tried anyway (the probe's limit may not fit a rebuilt kernel).
    if [ "$1" -eq 1 ]; then pass_over uml "$why"; return 1; fi
    echo "$prog: warning: $why" >&2
  fi
  choose uml
  run_uml
  return 0
}
try_qemu() {
  local why
  qemu_unavailable
  if [ -n "$why" ]; then pass_over qemu "$why"; return 1; fi
  local accel
  accel=$(qemu_accelerator)
  choose qemu "$accel"
  echo "qemu_accel=$accel" >>"$sb/timing.env"
  run_qemu "$accel"
  return 0
}

case "$mode" in
  host)
    if try_host_vcan; then choose host "$host_iface"; run_host; fi
    pass_over host "'ip link add type vcan' failed: $(head -n 1 "$sb/host-vcan.err")"
    no_backend ;;
  uml) try_uml 0 || no_backend; finish "$guest_rc" ;;
  qemu) try_qemu || no_backend; finish "$guest_rc" ;;
  auto)
    if try_host_vcan; then choose host "$host_iface"; run_host; fi
    pass_over host "'ip link add type vcan' failed: $(head -n 1 "$sb/host-vcan.err" 2>/dev/null)"
    if try_uml 1; then
      # A guest that never reached its init ran nothing of the script: QEMU may still work.
      if [ "$guest_rc" -ne 92 ]; then finish "$guest_rc"; fi
      pass_over uml "$(grep -m1 'did not boot' "$sb/stderr.txt" 2>/dev/null | sed "s/^$prog: error: //")"
      mv "$sb/stderr.txt" "$sb/uml-stderr.txt" 2>/dev/null
      mv "$sb/console.log" "$sb/uml-console.log" 2>/dev/null
    fi
    try_qemu || no_backend
    finish "$guest_rc" ;;
esac
