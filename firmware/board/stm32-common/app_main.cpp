// The application on the STM32 boards: fw::ControlApp over the configured table (float32 on the
// F407, Q31 on the F103), stepped by the TIM2 period interrupt, talking CAN through bxCAN.
#include <cstddef>
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/frame.hpp"
#include "firmware/app/app_state.hpp"
#include "firmware/board/common/app_instance.hpp"
#include "firmware/board/cortex-m/fault_report.hpp"
#include "firmware/board/stm32-common/board_hooks.hpp"
#include "firmware/board/stm32-common/stm32_hal.hpp"

namespace fopid::board {

// Acceptance filters straight from the protocol tables (avr.dbc): only what the controller reads.
const bxcan::FilterId kReceiveIds[] = {
    {can::avr::kMeasurement.id, false},
    {can::avr::kSetPoint.id, false},
    {can::avr::kDesignSelect.id, false},
};
const std::size_t kReceiveIdCount = sizeof(kReceiveIds) / sizeof(kReceiveIds[0]);
const std::uint32_t kControlPeriodUs = static_cast<std::uint32_t>(designs::table.ts_s * 1e6f + 0.5f);

can::Frame g_safe_command_frame{};
bool g_safe_command_ready = false;

}  // namespace fopid::board

namespace {
fopid::board::AppInstance* g_app = nullptr;
}  // namespace

void fopid_board_app_init(fopid::board::bxcan::Driver& can, fopid::board::ControlTimer& timer,
                          const fopid::board::BootReport& boot) {
  using namespace fopid;
  static board::Stm32Hal hal(can, timer);
  static const fw::AppConfig config = board::board_app_config();
  static board::AppInstance app(hal, config);
  g_app = &app;
  // The frame the fault handler sends: FAULT state with the configured safe field value. Its E2E
  // counter is fixed (0); the exciter sees at most one counter jump before the line goes quiet
  // and its own timeout takes over.
  can::avr::FieldCommand safe;
  safe.field_voltage_pu = config.safe_field_pu;
  safe.state = static_cast<std::uint8_t>(fw::State::fault);
  board::g_safe_command_frame = can::avr::encode(safe, 0);
  board::g_safe_command_ready = true;
  // The previous run's fault goes out once, before the first control step; take_previous_fault()
  // has cleared the record, so the next reset sends none unless a new fault is recorded. The
  // field-enable line stays low until the application reaches RUN (it starts in INIT/WAIT).
  if (boot.last_fault != nullptr && boot.can_ok) {
    const can::avr::FaultReportFrames report = board::fault_report_frames(*boot.last_fault);
    // Three empty mailboxes after start(), sent in request order: both frames are queued.
    (void)hal.can_transmit(report.first);
    (void)hal.can_transmit(report.second);
  }
}

void fopid_board_control_period(std::uint64_t now_us, bool overran) {
  (void)overran;  // the application measures its own period gap and counts overruns
  g_app->step(now_us);
  fopid::board::field_enable(g_app->app().status().state == fopid::fw::State::run);
}
