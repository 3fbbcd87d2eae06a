#pragma once
// What the bxCAN interrupts hand to the control step: data frames from the RX0 handler and error
// frames from the status-change (SCE) handler. The two handlers run at different priorities and
// preempt each other, so each has its own ring and its own counters (isr_ring.hpp says why one
// shared ring loses frames). The consumer takes error frames first: a bus-off is news the
// application should see before the data frames queued ahead of it.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "common/can/frame.hpp"
#include "firmware/board/stm32-common/isr_ring.hpp"

namespace fopid::board::bxcan {

template <class Preempt = NoPreempt>
class RxQueues {
 public:
  static constexpr std::size_t kDataRing = 16;
  static constexpr std::size_t kErrorRing = 4;

  RxQueues() = default;
  explicit RxQueues(Preempt data_preempt, Preempt error_preempt) : data_(data_preempt), errors_(error_preempt) {}

  // RX0 handler only.
  void push_data(const can::Frame& f) {
    if (!data_.push(f)) bump(data_drops_);
  }
  // SCE handler only.
  void push_error(const can::Frame& f) {
    if (!errors_.push(f)) bump(error_drops_);
  }
  // Thread mode only.
  bool receive(can::Frame& out) { return errors_.pop(out) || data_.pop(out); }

  // Each counter has one writer; a reader may see a value one event old, never a torn one.
  std::uint32_t data_drops() const { return data_drops_.load(std::memory_order_relaxed); }
  std::uint32_t error_drops() const { return error_drops_.load(std::memory_order_relaxed); }

 private:
  IsrRing<can::Frame, kDataRing, Preempt> data_;
  IsrRing<can::Frame, kErrorRing, Preempt> errors_;
  // One writer each: a load and a store, no read-modify-write instruction needed.
  static void bump(std::atomic<std::uint32_t>& c) { c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }
  std::atomic<std::uint32_t> data_drops_{0};
  std::atomic<std::uint32_t> error_drops_{0};
};

}  // namespace fopid::board::bxcan
