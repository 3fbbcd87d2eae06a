#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing. Quiet when nothing is missing.
# Sourced by scripts/test.sh and scripts/demo.sh.

fopid_packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  clang libclang-rt-14-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi
  qemu-system-arm
  python3
  user-mode-linux kmod iproute2 can-utils libmnl-dev
  gnuplot-nox
  libpagmo-dev
)

fopid_install_deps() {
  local missing=()
  local p
  for p in "${fopid_packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "fopid-avr: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
