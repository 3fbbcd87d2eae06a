#!/usr/bin/env bash
# fopid-vcan-sandbox: runs a command script with a working virtual CAN interface.
#
#   fopid-vcan-sandbox --results DIR [--mode auto|host|uml] [--timeout S] SCRIPT
#
# SCRIPT is a POSIX sh script (one command a line, `set -e` semantics are the script's own
# choice). It runs with these variables set:
#   FOPID_CAN_IFACE    the vcan interface to use (vcan0 in the UML guest)
#   FOPID_RESULTS_DIR  DIR, the only place the script should write to
#   FOPID_SANDBOX      "host" or "uml"
# Its stdout and stderr end up in DIR/sandbox/stdout.txt and DIR/sandbox/stderr.txt and are
# copied to this script's stdout/stderr afterwards. The exit code of SCRIPT is the exit code of
# this command; sandbox failures (no vcan, UML does not boot, guest hangs) exit with 90..99 and
# a message on stderr that names the problem:
#   90 usage error         93 CAN modules or vcan0 failed inside the guest
#   91 no way to get vcan  94 guest timed out
#   92 guest did not boot  95 guest booted but did not report an exit code
#
# Why two paths: the kernels of the build machines and CI have no CAN at all (socket(AF_CAN)
# fails), so the fallback boots Debian's User-Mode Linux kernel as an ordinary process (no root,
# no KVM) with the host file system as its root (hostfs), loads can, can-raw, can-dev and vcan
# from the UML module tree and brings vcan0 up. Where the host kernel has vcan and we may create
# links (CAP_NET_ADMIN), a uniquely named host vcan is used directly and removed afterwards.
# There is no skip: if neither path works the command fails with exit code 91.
#
# Timing (DIR/sandbox/timing.env): t_start, t_guest_init, t_vcan_up, t_script_end, t_end
# (seconds since the epoch; guest and host share the clock in UML), for boot-to-test figures.
set -uo pipefail

prog=fopid-vcan-sandbox
die() { local code=$1; shift; echo "$prog: error: $*" >&2; exit "$code"; }

results=""
mode=${FOPID_SANDBOX_MODE:-auto}
timeout_s=${FOPID_SANDBOX_TIMEOUT_S:-120}
uml_kernel=${FOPID_UML_KERNEL:-/usr/bin/linux.uml}
uml_modules=${FOPID_UML_MODULES:-/usr/lib/uml/modules}
uml_mem=${FOPID_UML_MEM:-256M}
guest_init=${FOPID_UML_INIT:-$(cd "$(dirname "$0")" && pwd)/fopid-uml-init}
script=""

while [ $# -gt 0 ]; do
  case "$1" in
    --results) [ $# -ge 2 ] || die 90 "--results needs a directory"; results=$2; shift 2 ;;
    --mode) [ $# -ge 2 ] || die 90 "--mode needs auto, host or uml"; mode=$2; shift 2 ;;
    --timeout) [ $# -ge 2 ] || die 90 "--timeout needs seconds"; timeout_s=$2; shift 2 ;;
    -h|--help) sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    -*) die 90 "unknown option '$1' (see --help)" ;;
    *) [ -z "$script" ] || die 90 "only one SCRIPT may be given ('$1' is extra)"; script=$1; shift ;;
  esac
done
[ -z "$script" ] && [ $# -ge 1 ] && { script=$1; shift; }
[ $# -eq 0 ] || die 90 "unexpected arguments: $*"
[ -n "$results" ] || die 90 "--results DIR is required"
[ -n "$script" ] || die 90 "a SCRIPT to run is required"
case "$mode" in auto|host|uml) ;; *) die 90 "--mode must be auto, host or uml, not '$mode'" ;; esac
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

finish() {
  local rc=$1
  echo "t_end=$(now)" >>"$sb/timing.env"
  [ -s "$sb/stdout.txt" ] && cat "$sb/stdout.txt"
  [ -s "$sb/stderr.txt" ] && cat "$sb/stderr.txt" >&2
  exit "$rc"
}

# --- host path -------------------------------------------------------------------------------
try_host_vcan() {
  command -v ip >/dev/null 2>&1 || return 1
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

# --- UML path --------------------------------------------------------------------------------
run_uml() {
  [ -x "$uml_kernel" ] || die 91 "no CAN on this kernel and no User-Mode Linux kernel at '$uml_kernel' (install Debian package user-mode-linux)"
  local ver
  ver=$(ls "$uml_modules" 2>/dev/null | sort -V | tail -n 1)
  [ -n "$ver" ] || die 91 "no UML module tree under '$uml_modules' (install Debian package user-mode-linux)"
  local kmods="$uml_modules/$ver/kernel"
  local m can_modules="net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko"
  for m in $can_modules; do
    [ -f "$kmods/$m" ] || die 91 "UML CAN module missing: $kmods/$m"
  done
  [ -x "$guest_init" ] || die 91 "guest init '$guest_init' not found (build the fopid-uml-init target)"

  # The guest is root on the host files: it only writes below $sb and $results, and the init
  # script is the only code that runs before the user's script.
  local init="$sb/init.sh"
  {
    echo '#!/bin/sh'
    printf "export PATH='%s'\n" "$PATH"
    printf "export HOME='%s'\n" "${HOME:-/root}"
    [ -n "${LD_LIBRARY_PATH:-}" ] && printf "export LD_LIBRARY_PATH='%s'\n" "$LD_LIBRARY_PATH"
    [ -n "${ASAN_OPTIONS:-}" ] && printf "export ASAN_OPTIONS='%s'\n" "$ASAN_OPTIONS"
    [ -n "${UBSAN_OPTIONS:-}" ] && printf "export UBSAN_OPTIONS='%s'\n" "$UBSAN_OPTIONS"
    # PID 1 is fopid-uml-init: one process mounts, loads the modules, raises vcan0 and runs the
    # script (a process start costs about 0.1 s in the guest; the shell needed nine).
    printf "exec '%s' --sandbox '%s' --results '%s' --script '%s' --cwd '%s' --iface vcan0" \
      "$guest_init" "$sb" "$results" "$script" "$PWD"
    for m in $can_modules; do printf " --module '%s'" "$kmods/$m"; done
    echo
  } >"$init"
  chmod +x "$init"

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
    init="$init" uml_dir="$sb/uml" con=null con0=fd:0,fd:1 quiet $fast_boot \
    </dev/null >"$sb/console.log" 2>&1 || krc=$?
  rm -rf "$sb/uml"
  if [ -f "$sb/rc" ]; then
    local rc
    rc=$(cat "$sb/rc")
    if [ "$rc" = 93 ] && [ -f "$sb/guest-error.txt" ]; then
      echo "$prog: error: vcan could not be provisioned in the UML guest: $(cat "$sb/guest-error.txt")" >>"$sb/stderr.txt"
    fi
    finish "$rc"
  fi
  if [ "$krc" -eq 124 ]; then
    echo "$prog: error: UML guest timed out after ${timeout_s} s (console: $sb/console.log)" >>"$sb/stderr.txt"
    finish 94
  fi
  if ! grep -q '^t_guest_init=' "$sb/timing.env"; then
    echo "$prog: error: UML guest did not boot (kernel '$uml_kernel' exited with $krc before running init); last console lines:" >>"$sb/stderr.txt"
    tail -n 5 "$sb/console.log" >>"$sb/stderr.txt"
    finish 92
  fi
  echo "$prog: error: UML guest booted but ended without an exit code (kernel exit $krc; console: $sb/console.log)" >>"$sb/stderr.txt"
  finish 95
}

host_iface=""
case "$mode" in
  host)
    try_host_vcan || die 91 "host vcan requested but 'ip link add type vcan' failed: $(cat "$sb/host-vcan.err")"
    run_host ;;
  uml) run_uml ;;
  auto)
    if try_host_vcan; then run_host; else run_uml; fi ;;
esac
