#!/usr/bin/env bash
# What a user gets from `cmake --install` and `cpack -G DEB`, used as a user would:
#   1. the installed fopid-tune runs and emits a float32 controller header;
#   2. examples/runtime-consumer builds against the installed package (find_package(fopid_runtime))
#      and that header, and runs;
#   3. the same sources built with pkg-config's flags give the same output;
#   4. the controller unit compiles for a Cortex-M4F with the arm-none-eabi compiler, freestanding
#      (no exceptions, no RTTI, no heap: a call to the allocator would not link below);
#   5. the .deb that cpack makes holds the programs and the sandbox's helpers, and its fopid-tune runs.
# usage: check_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null

version=$("$prefix/bin/fopid-tune" --version)
[ "$version" = "fopid-tune 0.1.0" ] || { echo "installed fopid-tune --version said '$version'"; exit 1; }
for f in bin/fopid-ctrl bin/fopid-hil-run bin/fopid-vcan-sandbox libexec/fopid-avr/fopid-guest-init \
         libexec/fopid-avr/fopid-guest-initramfs.cpio include/fopid/common/runtime/controller.hpp \
         share/fopid_runtime/cmake/fopid_runtime-config.cmake share/pkgconfig/fopid_runtime.pc; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
for f in "$prefix"/bin/*; do
  case "$(basename "$f")" in test_*|bench_*|fuzz_*) echo "a test program was installed: $f"; exit 1 ;; esac
done

"$prefix/bin/fopid-tune" emit --gains 0.963224,0.359946,0.281638,0.549116,1.830795 --ts 0.001 \
  --realization float32 --band 0.01,1000 --name avr_b1 --out "$work/gen" >/dev/null

cmake -S "$src/examples/runtime-consumer" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DAVR_DESIGN_HEADER="$work/gen/avr_b1.h" -DAVR_DESIGN_NAMESPACE=avr_b1 >/dev/null
cmake --build "$work/example" >/dev/null
"$work/example/avr_step" >"$work/cmake.out"
grep -q "^sample 1000: field command" "$work/cmake.out" || { echo "avr_step printed:"; cat "$work/cmake.out"; exit 1; }

cflags=$(PKG_CONFIG_PATH="$prefix/share/pkgconfig" pkg-config --cflags fopid_runtime)
ex=$src/examples/runtime-consumer
# shellcheck disable=SC2086
g++ -std=c++17 $cflags "-DAVR_DESIGN_HEADER=\"$work/gen/avr_b1.h\"" -DAVR_DESIGN_NAMESPACE=avr_b1 -I"$ex" \
  "$ex/avr_controller.cpp" "$ex/main.cpp" -o "$work/avr_step_pc"
"$work/avr_step_pc" >"$work/pkgconfig.out"
cmp "$work/cmake.out" "$work/pkgconfig.out" || { echo "the two builds disagree"; exit 1; }

# shellcheck disable=SC2086
arm-none-eabi-g++ -std=c++17 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2 \
  -fno-exceptions -fno-rtti -ffreestanding $cflags "-DAVR_DESIGN_HEADER=\"$work/gen/avr_b1.h\"" \
  -DAVR_DESIGN_NAMESPACE=avr_b1 -I"$ex" -c "$ex/avr_controller.cpp" -o "$work/avr_controller_m4.o"
if arm-none-eabi-nm -u "$work/avr_controller_m4.o" | grep -E 'malloc|_Znw|__cxa_throw|__cxa_allocate'; then
  echo "the firmware unit needs the heap or exceptions"
  exit 1
fi

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" >/dev/null)
deb=$(ls "$work"/deb/*.deb)
dpkg-deb -x "$deb" "$work/deb/root"
[ -x "$work/deb/root/usr/bin/fopid-tune" ] || { echo "the .deb has no /usr/bin/fopid-tune"; exit 1; }
[ -e "$work/deb/root/usr/libexec/fopid-avr/fopid-guest-initramfs.cpio" ] || { echo "the .deb lacks the sandbox helpers"; exit 1; }
[ "$("$work/deb/root/usr/bin/fopid-tune" --version)" = "fopid-tune 0.1.0" ] || { echo "the .deb's fopid-tune does not run"; exit 1; }
dpkg-deb -f "$deb" Depends | grep -q libfmt9 || { echo "the .deb does not depend on libfmt9"; exit 1; }
echo "installed, built against, cross-compiled and packaged: $(basename "$deb")"
