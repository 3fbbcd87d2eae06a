// The bxCAN receive path under nesting: the RX0 handler (priority 0) preempts the status-change
// handler (priority 0x80), and both preempt the control step that consumes. The rings' test seam
// runs the preempting handler at every step of push and pop; every frame must arrive exactly
// once, in its source's order, and a full ring must count what it drops.
#include "firmware/board/stm32-common/rx_queues.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

namespace {

using fopid::can::Frame;

// Runs `at` once, when its ring reaches step `armed_step`.
struct Seam {
  int armed_step = -1;
  std::function<void()> at;
  void fire(int step) {
    if (step != armed_step || !at) return;
    auto f = std::move(at);
    at = nullptr;
    f();
  }
};

struct Hook {
  Seam* seam = nullptr;
  void operator()(int step) const {
    if (seam != nullptr) seam->fire(step);
  }
};

using Queues = fopid::board::bxcan::RxQueues<Hook>;

Frame data_frame(std::uint32_t id) {
  Frame f;
  f.id = id;
  f.dlc = 2;
  f.data[0] = static_cast<std::uint8_t>(id);
  f.data[1] = static_cast<std::uint8_t>(id >> 8);
  return f;
}

Frame error_frame(std::uint8_t n) {
  Frame f;
  f.error = true;
  f.id = 0x040;
  f.dlc = 8;
  f.data[1] = n;
  return f;
}

struct Drained {
  std::vector<std::uint32_t> data_ids;
  std::vector<int> error_numbers;
};

Drained drain(Queues& q) {
  Drained d;
  Frame f;
  while (q.receive(f)) {
    if (f.error) {
      d.error_numbers.push_back(f.data[1]);
    } else {
      // A stale or torn slot would not match its own payload.
      EXPECT_EQ(f.data[0] | (f.data[1] << 8), static_cast<int>(f.id));
      d.data_ids.push_back(f.id);
    }
  }
  return d;
}

std::vector<std::uint32_t> ids(std::uint32_t first, std::uint32_t last) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = first; i <= last; ++i) v.push_back(i);
  return v;
}

constexpr int kSteps = fopid::board::IsrRing<Frame, 4>::kPushSteps;

}  // namespace

TEST(RxQueues, Rx0PreemptingTheStatusHandlerAtEveryStepLosesNothing) {
  for (int step = 0; step < kSteps; ++step) {
    Seam data_seam, error_seam;
    Queues q(Hook{&data_seam}, Hook{&error_seam});
    q.push_data(data_frame(1));
    q.push_error(error_frame(1));
    error_seam.armed_step = step;
    error_seam.at = [&] { q.push_data(data_frame(2)); };
    q.push_error(error_frame(2));
    ASSERT_FALSE(error_seam.at) << "the seam did not fire at step " << step;
    const Drained d = drain(q);
    EXPECT_EQ(d.data_ids, ids(1, 2)) << "step " << step;
    EXPECT_EQ(d.error_numbers, (std::vector<int>{1, 2})) << "step " << step;
    EXPECT_EQ(q.data_drops() + q.error_drops(), 0u);
  }
}

TEST(RxQueues, TheStatusHandlerPreemptingRx0AtEveryStepLosesNothing) {
  for (int step = 0; step < kSteps; ++step) {
    Seam data_seam, error_seam;
    Queues q(Hook{&data_seam}, Hook{&error_seam});
    data_seam.armed_step = step;
    data_seam.at = [&] { q.push_error(error_frame(7)); };
    q.push_data(data_frame(5));
    ASSERT_FALSE(data_seam.at);
    const Drained d = drain(q);
    EXPECT_EQ(d.data_ids, ids(5, 5));
    EXPECT_EQ(d.error_numbers, (std::vector<int>{7}));
  }
}

TEST(RxQueues, EitherHandlerPreemptingTheConsumerAtEveryStepLosesNothing) {
  for (int step = 0; step < fopid::board::IsrRing<Frame, 4>::kPopSteps; ++step) {
    for (const bool from_rx0 : {true, false}) {
      Seam data_seam, error_seam;
      Queues q(Hook{&data_seam}, Hook{&error_seam});
      for (std::uint32_t i = 1; i <= 3; ++i) q.push_data(data_frame(i));
      q.push_error(error_frame(1));
      // Preempt the consumer inside the pop of the ring it is reading.
      Seam& seam = from_rx0 ? data_seam : error_seam;
      seam.armed_step = step;
      if (from_rx0) {
        // The error ring is read first; skip its frame so that the data ring's pop is the one preempted.
        Frame f;
        ASSERT_TRUE(q.receive(f));
        ASSERT_TRUE(f.error);
        seam.at = [&] { q.push_data(data_frame(4)); };
      } else {
        seam.at = [&] { q.push_error(error_frame(2)); };
      }
      Drained d = drain(q);
      ASSERT_FALSE(seam.at) << "the seam did not fire at step " << step;
      EXPECT_EQ(d.data_ids, from_rx0 ? ids(1, 4) : ids(1, 3)) << "step " << step;
      EXPECT_EQ(d.error_numbers, from_rx0 ? std::vector<int>{} : (std::vector<int>{1, 2})) << "step " << step;
    }
  }
}

TEST(RxQueues, AFullRingCountsTheFrameItDropsEvenWhenTheConsumerIsPreemptedMidPop) {
  for (int step = 0; step < fopid::board::IsrRing<Frame, 4>::kPopSteps; ++step) {
    Seam data_seam, error_seam;
    Queues q(Hook{&data_seam}, Hook{&error_seam});
    const auto n = static_cast<std::uint32_t>(Queues::kDataRing);
    for (std::uint32_t i = 1; i <= n; ++i) q.push_data(data_frame(i));
    data_seam.armed_step = step;
    data_seam.at = [&] { q.push_data(data_frame(100)); };
    Frame f;
    ASSERT_TRUE(q.receive(f));
    EXPECT_EQ(f.id, 1u);
    // The slot is free only once the pop has published its tail: before that the push must drop.
    const Drained d = drain(q);
    EXPECT_EQ(d.data_ids.size() + 1 + q.data_drops(), static_cast<std::size_t>(n) + 1) << "step " << step;
    EXPECT_EQ(q.data_drops(), 1u) << "step " << step;
    EXPECT_EQ(d.data_ids, ids(2, n)) << "step " << step;
  }
}

// Why each handler has its own ring: the same seam finds the lost frame in one shared ring.
TEST(RxQueues, OneRingSharedByTwoNestingHandlersLosesAFrame) {
  Seam seam;
  fopid::board::IsrRing<Frame, 16, Hook> shared{Hook{&seam}};
  seam.armed_step = 1;  // after the status handler read head_, before it published head_ + 1
  seam.at = [&] { shared.push(data_frame(2)); };
  shared.push(error_frame(1));
  std::vector<Frame> got;
  Frame f;
  while (shared.pop(f)) got.push_back(f);
  ASSERT_EQ(got.size(), 1u) << "two frames pushed, one survives: the preempting handler's slot was overwritten";
  EXPECT_TRUE(got[0].error);
}
