#!/usr/bin/env bash
# Every program a user may start answers --help on stdout with exit 0, and has no side effect:
# run from an empty folder, the folder stays empty (fopid-pil-designs once made a folder named
# "--help"; fopid-guest-init would have powered the machine off).
#   check_help.sh BIN_DIR WORK_DIR
set -uo pipefail
bin=$1 work=$2
rc=0
for p in fopid-tune fopid-ctrl fopid-hil-run fopid-hil-plant fopid-hil-study fopid-bus-record fopid-can-probe \
         fopid-vcan-sandbox fopid-guest-kernel fopid-guest-init fopid-xsave-probe fopid-pil-designs; do
  d=$work/$p
  rm -rf "$d"
  mkdir -p "$d"
  out=$(cd "$d" && timeout 20 "$bin/$p" --help 2>"$work/$p.err")
  code=$?
  if [ "$code" -ne 0 ]; then echo "$p --help exited $code: $(head -n 2 "$work/$p.err")"; rc=1; fi
  if [ -z "$out" ]; then echo "$p --help printed nothing on stdout"; rc=1; fi
  if [ -n "$(ls -A "$d")" ]; then echo "$p --help created: $(ls -A "$d" | tr '\n' ' ')"; rc=1; fi
done
exit "$rc"
