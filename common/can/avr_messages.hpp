#pragma once
// The fopid-avr CAN protocol as constexpr tables, mirroring common/can/avr.dbc signal by signal.
// Named signals (kMeasTerminalVoltage, ...) let code address a signal without an index or a string.
// Every message starts with the E2E header: CRC-8 in byte 0, rolling counter in bits 8..11.
#include <cstdint>

#include "common/can/signal.hpp"

namespace fopid::can::avr {

// Voltage LSB of measurement and set-point: 2^-22 pu (about 0.24 micro-pu), exactly a float32 ulp
// between 2 and 4 pu, so encode and decode are exact in float32 and the bus adds no quantisation
// beyond the controller's own number format. A FOPID derivative s^1.8 realised up to 1e3 rad/s has
// a high-frequency gain near 1e5: one LSB of 1e-4 pu moved the field command by about 10 pu, the
// loop chattered between its limits (hil/README.md has the measurements).
inline constexpr float kVoltageLsb_pu = 1.0f / 4194304.0f;  // 2^-22

// AVR_Measurement 0x100, PLANT -> CTRL, every control period.
inline constexpr SignalSpec kMeasurementSignals[] = {
    {"Meas_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"Meas_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"Meas_TerminalVoltage", 16, 24, false, kVoltageLsb_pu, 0.0f, 0.0f, 3.0f, "pu"},
};
inline constexpr MessageSpec kMeasurement{"AVR_Measurement", 0x100, 5, Node::plant, Node::ctrl,
                                          1, 0x1101, kMeasurementSignals, 3};
inline constexpr const SignalSpec& kMeasTerminalVoltage = kMeasurementSignals[2];

// AVR_FieldCommand 0x110, CTRL -> EXC, every control period.
inline constexpr SignalSpec kFieldCommandSignals[] = {
    {"Cmd_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"Cmd_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"Cmd_State", 12, 4, false, 1.0f, 0.0f, 0.0f, 3.0f, ""},
    {"Cmd_FieldVoltage", 16, 16, true, 0.001f, 0.0f, -30.0f, 30.0f, "pu"},
};
inline constexpr MessageSpec kFieldCommand{"AVR_FieldCommand", 0x110, 4, Node::ctrl, Node::exc,
                                           1, 0x1102, kFieldCommandSignals, 4};
inline constexpr const SignalSpec& kCmdState = kFieldCommandSignals[2];
inline constexpr const SignalSpec& kCmdFieldVoltage = kFieldCommandSignals[3];

// AVR_SetPoint 0x120, OPER -> CTRL, 10 Hz.
inline constexpr SignalSpec kSetPointSignals[] = {
    {"Sp_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"Sp_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"Sp_Enable", 12, 1, false, 1.0f, 0.0f, 0.0f, 1.0f, ""},
    {"Sp_VoltageRef", 16, 24, false, kVoltageLsb_pu, 0.0f, 0.0f, 3.0f, "pu"},
};
inline constexpr MessageSpec kSetPoint{"AVR_SetPoint", 0x120, 5, Node::oper, Node::ctrl,
                                       100, 0x1103, kSetPointSignals, 4};
inline constexpr const SignalSpec& kSpEnable = kSetPointSignals[2];
inline constexpr const SignalSpec& kSpVoltageRef = kSetPointSignals[3];

// AVR_DesignSelect 0x130, OPER -> CTRL, on event.
inline constexpr SignalSpec kDesignSelectSignals[] = {
    {"Ds_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"Ds_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"Ds_DesignIndex", 16, 8, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
};
inline constexpr MessageSpec kDesignSelect{"AVR_DesignSelect", 0x130, 3, Node::oper, Node::ctrl,
                                           0, 0x1104, kDesignSelectSignals, 3};
inline constexpr const SignalSpec& kDsDesignIndex = kDesignSelectSignals[2];

// AVR_Status 0x140, CTRL -> OPER, 100 Hz. Counters wrap modulo 256.
inline constexpr SignalSpec kStatusSignals[] = {
    {"St_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"St_State", 12, 4, false, 1.0f, 0.0f, 0.0f, 3.0f, ""},
    {"St_FaultFlags", 16, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_BadFrames", 24, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_StaleFrames", 32, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_MissedFrames", 40, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_Overruns", 48, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"St_LoopTime", 56, 8, false, 4.0f, 0.0f, 0.0f, 1020.0f, "us"},
};
inline constexpr MessageSpec kStatus{"AVR_Status", 0x140, 8, Node::ctrl, Node::oper,
                                     10, 0x1105, kStatusSignals, 9};
inline constexpr const SignalSpec& kStState = kStatusSignals[2];
inline constexpr const SignalSpec& kStFaultFlags = kStatusSignals[3];
inline constexpr const SignalSpec& kStBadFrames = kStatusSignals[4];
inline constexpr const SignalSpec& kStStaleFrames = kStatusSignals[5];
inline constexpr const SignalSpec& kStMissedFrames = kStatusSignals[6];
inline constexpr const SignalSpec& kStOverruns = kStatusSignals[7];
inline constexpr const SignalSpec& kStLoopTime = kStatusSignals[8];

// AVR_Status2 0x141, CTRL -> OPER, 10 Hz. Counters wrap modulo 256.
inline constexpr SignalSpec kStatus2Signals[] = {
    {"S2_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"S2_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"S2_ActiveDesign", 12, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"S2_LoopTimeMax", 16, 16, false, 1.0f, 0.0f, 0.0f, 65535.0f, "us"},
    {"S2_ErrorFrames", 32, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"S2_TxFailures", 40, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"S2_RxDropped", 48, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"S2_Timeouts", 56, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
};
inline constexpr MessageSpec kStatus2{"AVR_Status2", 0x141, 8, Node::ctrl, Node::oper,
                                      100, 0x1106, kStatus2Signals, 8};
inline constexpr const SignalSpec& kS2ActiveDesign = kStatus2Signals[2];
inline constexpr const SignalSpec& kS2LoopTimeMax = kStatus2Signals[3];
inline constexpr const SignalSpec& kS2ErrorFrames = kStatus2Signals[4];
inline constexpr const SignalSpec& kS2TxFailures = kStatus2Signals[5];
inline constexpr const SignalSpec& kS2RxDropped = kStatus2Signals[6];
inline constexpr const SignalSpec& kS2Timeouts = kStatus2Signals[7];

// AVR_FaultReport 0x150 and AVR_FaultReport2 0x151, CTRL -> OPER, once after a reset that followed
// a recorded fault (event-driven, never periodic). The record (cause, PC, LR, CFSR, HFSR: 132 bits)
// does not fit one classic frame behind the 12-bit E2E header, so it is split over two messages
// sent back to back: CFSR in two lossless halves, HFSR as the 4-bit flag set of its three defined
// bits (common/can/fault_report.hpp joins them again).
inline constexpr float kU32Max = 4294967295.0f;  // rounds to 2^32 in float; raw values are exact
inline constexpr SignalSpec kFaultReportSignals[] = {
    {"Fr_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"Fr_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"Fr_Cause", 12, 4, false, 1.0f, 0.0f, 1.0f, 8.0f, ""},
    {"Fr_PC", 16, 32, false, 1.0f, 0.0f, 0.0f, kU32Max, ""},
    {"Fr_CfsrMemBus", 48, 16, false, 1.0f, 0.0f, 0.0f, 65535.0f, ""},
};
inline constexpr MessageSpec kFaultReport{"AVR_FaultReport", 0x150, 8, Node::ctrl, Node::oper,
                                          0, 0x1107, kFaultReportSignals, 5};
inline constexpr const SignalSpec& kFrCause = kFaultReportSignals[2];
inline constexpr const SignalSpec& kFrPc = kFaultReportSignals[3];
inline constexpr const SignalSpec& kFrCfsrMemBus = kFaultReportSignals[4];

inline constexpr SignalSpec kFaultReport2Signals[] = {
    {"F2_CRC", 0, 8, false, 1.0f, 0.0f, 0.0f, 255.0f, ""},
    {"F2_Counter", 8, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"F2_HfsrFlags", 12, 4, false, 1.0f, 0.0f, 0.0f, 15.0f, ""},
    {"F2_LR", 16, 32, false, 1.0f, 0.0f, 0.0f, kU32Max, ""},
    {"F2_CfsrUsage", 48, 16, false, 1.0f, 0.0f, 0.0f, 65535.0f, ""},
};
inline constexpr MessageSpec kFaultReport2{"AVR_FaultReport2", 0x151, 8, Node::ctrl, Node::oper,
                                           0, 0x1108, kFaultReport2Signals, 5};
inline constexpr const SignalSpec& kF2HfsrFlags = kFaultReport2Signals[2];
inline constexpr const SignalSpec& kF2Lr = kFaultReport2Signals[3];
inline constexpr const SignalSpec& kF2CfsrUsage = kFaultReport2Signals[4];

inline constexpr const MessageSpec* kAllMessages[] = {&kMeasurement, &kFieldCommand, &kSetPoint,
                                                      &kDesignSelect, &kStatus,      &kStatus2,
                                                      &kFaultReport, &kFaultReport2};
inline constexpr std::uint8_t kMessageCount = 8;

// Every message of this protocol places the E2E header identically.
inline constexpr std::uint8_t kCrcSignal = 0;
inline constexpr std::uint8_t kCounterSignal = 1;

}  // namespace fopid::can::avr
