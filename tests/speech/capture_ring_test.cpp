// SampleRing: order across the wrap, what a full ring drops, and one producer and one consumer
// thread handing over a long counted sequence without loss or reordering.
#include <gtest/gtest.h>

#include <numeric>
#include <thread>
#include <vector>

#include "mesen/speech/capture_ring.hpp"

using mesen::speech::SampleRing;

TEST(SampleRing, KeepsOrderAcrossTheWrap) {
  SampleRing ring(5);
  std::vector<float> out(5);
  float next_in = 0, next_out = 0;
  for (int round = 0; round < 7; ++round) {  // 3 in, 3 out: the slots wrap every few rounds
    const std::vector<float> in = {next_in, next_in + 1, next_in + 2};
    ASSERT_EQ(ring.write(in), 3u);
    next_in += 3;
    ASSERT_EQ(ring.available(), 3u);
    ASSERT_EQ(ring.read(out), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], next_out++);
  }
  EXPECT_EQ(ring.available(), 0u);
  EXPECT_EQ(ring.read(out), 0u);
}

TEST(SampleRing, FullRingDropsTheNewest) {
  SampleRing ring(4);
  EXPECT_EQ(ring.write(std::vector<float>{1, 2, 3}), 3u);
  EXPECT_EQ(ring.write(std::vector<float>{4, 5, 6}), 1u);  // only 4 fits
  EXPECT_EQ(ring.write(std::vector<float>{7}), 0u);
  std::vector<float> out(8);
  ASSERT_EQ(ring.read(out), 4u);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[3], 4);
}

TEST(SampleRing, ClearForgetsWhatWaits) {
  SampleRing ring(4);
  ring.write(std::vector<float>{1, 2});
  ring.clear();
  EXPECT_EQ(ring.available(), 0u);
  ring.write(std::vector<float>{3});
  std::vector<float> out(4);
  ASSERT_EQ(ring.read(out), 1u);
  EXPECT_EQ(out[0], 3);
}

TEST(SampleRing, TwoThreadsHandOverEverySampleInOrder) {
  constexpr std::size_t kTotal = 1'000'000;  // exact in float up to 2^24
  SampleRing ring(1000);  // small, so both the full and the empty ring are hit often
  std::thread producer([&] {
    std::vector<float> chunk(97);
    std::size_t sent = 0;
    while (sent < kTotal) {
      const std::size_t n = std::min(chunk.size(), kTotal - sent);
      std::iota(chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(n), static_cast<float>(sent));
      std::size_t done = 0;
      while (done < n) {  // retry what a full ring refused
        done += ring.write(std::span<const float>(chunk.data() + done, n - done));
        if (done < n) std::this_thread::yield();
      }
      sent += n;
    }
  });
  std::vector<float> out(61);
  std::size_t received = 0, wrong = 0;
  while (received < kTotal) {
    const std::size_t n = ring.read(out);
    for (std::size_t i = 0; i < n; ++i)
      if (out[i] != static_cast<float>(received + i)) ++wrong;
    received += n;
    if (n == 0) std::this_thread::yield();
  }
  producer.join();
  EXPECT_EQ(received, kTotal);
  EXPECT_EQ(wrong, 0u);
}
