#pragma once
// A ring with exactly one producer and one consumer on a single core, where the producer is one
// interrupt handler and the consumer is thread mode (or a lower-priority handler). Correct
// however the two nest, because each index has one writer: the producer writes only head_, the
// consumer only tail_. The slot is written before head_ is published (release) and read after
// head_ is observed (acquire), so neither the compiler nor the core can let the consumer read a
// slot the producer has not finished. On Cortex-M3/M4 these are plain word loads and stores
// with DMB barriers; no interrupt masking is needed.
//
// Two interrupt handlers must never share one ring: a higher-priority handler that preempts the
// other between its read of head_ and its store of head_ + 1 publishes a slot that the resumed
// handler then overwrites and publishes again, so one frame is lost and the consumer can read a
// stale slot. Give each producer its own ring (firmware/board/stm32-common/rx_queues.hpp).
//
// `Preempt` is a test seam: it is called between the steps of push and pop with the step's
// index, so a host test can run another handler at every point where a real one could preempt.
// The default does nothing and compiles away.
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace fopid::board {

struct NoPreempt {
  void operator()(int) const {}
};

template <class T, std::size_t N, class Preempt = NoPreempt>
class IsrRing {
  static_assert(N > 0 && (N & (N - 1)) == 0, "the capacity must be a power of two (indices wrap at 2^32)");

 public:
  static constexpr std::size_t kCapacity = N;
  static constexpr int kPushSteps = 3;
  static constexpr int kPopSteps = 3;

  explicit IsrRing(Preempt preempt = {}) : preempt_(preempt) {}

  // Producer side. False when the ring is full (the frame is dropped; the caller counts it).
  bool push(const T& value) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    preempt_(0);
    const std::uint32_t tail = tail_.load(std::memory_order_acquire);
    preempt_(1);
    if (head - tail == N) return false;
    slots_[head % N] = value;
    preempt_(2);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. False when empty.
  bool pop(T& out) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    preempt_(0);
    const std::uint32_t head = head_.load(std::memory_order_acquire);
    preempt_(1);
    if (tail == head) return false;
    out = slots_[tail % N];
    preempt_(2);
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

 private:
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "the indices must be lock-free words");
  T slots_[N] = {};
  std::atomic<std::uint32_t> head_{0};
  std::atomic<std::uint32_t> tail_{0};
  Preempt preempt_;
};

}  // namespace fopid::board
