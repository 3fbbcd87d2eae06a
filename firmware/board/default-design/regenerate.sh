#!/usr/bin/env bash
# Writes the default designs that the STM32 presets flash when no FOPID_FW_DESIGNS_HEADER is given:
# the PID D2 of Pan & Das (2013), Table 2 (Kp 0.059836, Ki 0.055538, Kd 0.345352), a PID because
# its measurement-noise gain is modest, as deployed under the default deployment profile (1 ms,
# command limits of +-5 pu); float32 for the Cortex-M4F (STM32F407), Q31 for the Cortex-M3
# (STM32F103). The committed files are kept equal to this script's output by the test
# default_design_is_what_emit_writes.
#   regenerate.sh FOPID_TUNE OUT_DIR
set -euo pipefail
tune=$1 out=$2
common=(emit --controller pid --gains 0.059836,0.055538,0.345352 --strict --out "$out")
"$tune" "${common[@]}" --realization float32 --name avr_default_f32 >/dev/null
"$tune" "${common[@]}" --realization q31 --name avr_default_q31 >/dev/null
