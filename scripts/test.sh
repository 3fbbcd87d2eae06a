#!/usr/bin/env bash
# Installs what is missing, builds everything, runs every test (unit, cli, deps, sil, pil, fuzz
# smoke). Where the vcan sandbox's automatic choice is not the QEMU guest (a host vcan, or UML),
# the SIL and PIL tests run a second time through the QEMU guest, so both backends are proven.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
source scripts/lib/deps.sh
fopid_install_deps

jobs=$(nproc)
cmake --preset release >/dev/null
cmake --build --preset release -j"$jobs" >build/release/build.log 2>&1 \
  || { cat build/release/build.log; exit 1; }
rc=0
ctest --preset release -j"$jobs" || rc=$?

if [ -z "${FOPID_SANDBOX_MODE:-}" ]; then
  probe=build/release/test-results/sandbox-choice
  rm -rf "$probe"
  mkdir -p "$probe"
  echo 'exit 0' >"$probe/script.sh"
  build/release/bin/fopid-vcan-sandbox --results "$probe" "$probe/script.sh" 2>/dev/null || true
  chosen=$(sed -n 's/^backend=//p' "$probe/sandbox/timing.env" 2>/dev/null | tail -n 1)
  echo "vcan sandbox: auto chooses '${chosen:-nothing}' on this machine"
  if [ "$chosen" != qemu ]; then
    echo "== the SIL and PIL tests again, through the QEMU guest (FOPID_SANDBOX_MODE=qemu)"
    FOPID_SANDBOX_MODE=qemu ctest --preset release -j"$jobs" -L 'sil|pil' || rc=$?
  fi
fi
exit "$rc"
