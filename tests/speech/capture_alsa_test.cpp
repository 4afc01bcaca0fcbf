// The real capture path, PortAudio and ALSA, on devices that play files (virtual_alsa.hpp): the
// samples read equal the file's, both wirings; a missing device, a refused rate and a device that
// stops are seat states with clear messages, and seats come back when their devices do.
//
// The capture never blocks, so waiting for it means polling it, with a deadline that fails the
// test (never a fixed sleep standing in for a condition). The file devices run as fast as they
// are read (ALSA's null plugin has no clock), so their data is there within milliseconds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <thread>

#include "mesen/speech/capture.hpp"
#include "virtual_alsa.hpp"

using namespace mesen::speech;
using mesen::test::FifoWriter;
using mesen::test::test_pattern;
using mesen::test::VirtualAlsa;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

constexpr double kDeadline_s = 30;  // generous for a loaded CI machine under sanitizers

bool eventually(const std::function<bool()>& done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kDeadline_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the poll interval, as a show frame would be
  }
  return true;
}

// Appends the frames waiting for `seat` to `out`, at most 50 (0.5 s): the file devices refill as
// fast as they are read, so "all that waits" need not end.
void drain(AudioCapture& capture, int seat, std::vector<float>& out) {
  std::vector<float> frame(static_cast<std::size_t>(capture.frame_samples()));
  for (int n = 0; n < 50 && capture.read(seat, frame); ++n) out.insert(out.end(), frame.begin(), frame.end());
}

// The int16 → float scaling PortAudio and the capture promise: x / 32768, exact for every x.
std::vector<float> as_float(const std::vector<std::int16_t>& samples) {
  std::vector<float> out;
  for (std::int16_t s : samples) out.push_back(static_cast<float>(s) / 32768.0f);
  return out;
}

std::vector<std::int16_t> interleave(const std::vector<std::int16_t>& a, const std::vector<std::int16_t>& b) {
  std::vector<std::int16_t> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(a[i]);
    out.push_back(b[i]);
  }
  return out;
}

// Where `expected` starts in `got` (the first position from which every sample is equal), or -1.
// The pattern has no repeats, so only the true start can match all of it.
long find_exact(const std::vector<float>& got, const std::vector<float>& expected, std::size_t max_offset) {
  for (std::size_t at = 0; at <= max_offset && at + expected.size() <= got.size(); ++at)
    if (std::equal(expected.begin(), expected.end(), got.begin() + static_cast<std::ptrdiff_t>(at)))
      return static_cast<long>(at);
  return -1;
}

}  // namespace

TEST(CaptureThroughAlsa, MultiChannelDeviceSamplesEqualTheFile) {
  VirtualAlsa alsa;
  const std::size_t frames = 24000;  // 0.5 s at 48 kHz
  const std::vector<std::int16_t> left = test_pattern(frames, 1), right = test_pattern(frames, 2);
  alsa.add_device("mesen_two_mics", 2, 48000, interleave(left, right));
  alsa.write_config();

  CaptureConfig config = CaptureConfig::one_device(CaptureDevice::named("mesen_two_mics"), 2);
  config.buffer_s = 2;  // holds the whole file while the test reads
  AudioCapture capture(config, 0.0);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(capture.status(k).state, SeatState::Running) << capture.status(k).message;
    EXPECT_EQ(capture.status(k).device, "mesen_two_mics");
    EXPECT_EQ(capture.status(k).device_rate_hz, 48000);
  }
  EXPECT_EQ(capture.frame_samples(), 480);

  std::vector<float> got[2];
  const std::size_t margin = 4800;  // room for samples ahead of the file's first, were there any
  ASSERT_TRUE(eventually([&] {
    for (int k = 0; k < 2; ++k) drain(capture, k, got[k]);
    capture.update(0.0);
    return got[0].size() >= frames + margin && got[1].size() >= frames + margin;
  }));
  const long at0 = find_exact(got[0], as_float(left), margin);
  const long at1 = find_exact(got[1], as_float(right), margin);
  ASSERT_GE(at0, 0) << "seat 0 does not hold channel 0 of the file";
  EXPECT_EQ(at1, at0) << "channel 1 should reach seat 1 from the same moment";
  EXPECT_EQ(capture.status(0).state, SeatState::Running);
}

TEST(CaptureThroughAlsa, DevicePerSeatSamplesEqualEachFile) {
  VirtualAlsa alsa;
  const std::size_t frames = 16000;  // 1 s at 16 kHz: the capture runs at 16 kHz, no resampling
  const std::vector<std::int16_t> a = test_pattern(frames, 3), b = test_pattern(frames, 4);
  alsa.add_device("mesen_mic_a", 1, 16000, a);
  alsa.add_device("mesen_mic_b", 1, 16000, b);
  alsa.write_config();

  CaptureConfig config = CaptureConfig::device_per_seat({CaptureDevice::named("mesen_mic_a"),
                                                         CaptureDevice::named("MESEN_MIC_B")});
  config.rate_hz = 16000;
  config.buffer_s = 2;
  AudioCapture capture(config, 0.0);
  ASSERT_EQ(capture.status(0).state, SeatState::Running) << capture.status(0).message;
  ASSERT_EQ(capture.status(1).state, SeatState::Running) << capture.status(1).message;
  EXPECT_EQ(capture.status(1).device, "mesen_mic_b");
  EXPECT_EQ(capture.frame_samples(), 160);

  std::vector<float> got[2];
  const std::size_t margin = 1600;
  ASSERT_TRUE(eventually([&] {
    for (int k = 0; k < 2; ++k) drain(capture, k, got[k]);
    return got[0].size() >= frames + margin && got[1].size() >= frames + margin;
  }));
  EXPECT_GE(find_exact(got[0], as_float(a), margin), 0) << "seat 0 should hold mesen_mic_a's file";
  EXPECT_GE(find_exact(got[1], as_float(b), margin), 0) << "seat 1 should hold mesen_mic_b's file";
}

TEST(CaptureThroughAlsa, DeviceAtAnotherRateIsResampled) {
  // A 16 kHz device and 48 kHz frames: the capture resamples. Truth: the file's own samples.
  // Every third output instant is an input instant (libsamplerate keeps the time origin), where a
  // band-limited interpolation of this band-limited tone must give back the input sample.
  VirtualAlsa alsa;
  const std::size_t frames = 16000;
  std::vector<std::int16_t> tone(frames);
  for (std::size_t i = 0; i < frames; ++i)  // 250 Hz at half scale
    tone[i] = static_cast<std::int16_t>(std::lround(16384.0 * std::sin(2 * std::numbers::pi * 250.0 * static_cast<double>(i) / 16000.0)));
  alsa.add_device("mesen_mic_16k", 1, 16000, tone);
  alsa.write_config();

  CaptureConfig config = CaptureConfig::one_device(CaptureDevice::named("mesen_mic_16k", 16000), 1);
  config.buffer_s = 2;
  AudioCapture capture(config, 0.0);
  ASSERT_EQ(capture.status(0).state, SeatState::Running) << capture.status(0).message;
  EXPECT_EQ(capture.status(0).device_rate_hz, 16000);

  std::vector<float> got;
  ASSERT_TRUE(eventually([&] {
    drain(capture, 0, got);
    return got.size() >= 3 * frames;
  }));
  // Output n is at time n / 48000 s; every third one is at input sample n / 3. Skip the first
  // 10 ms (the converter filling) and compare 0.9 s.
  double worst = 0;
  for (std::size_t i = 160; i < frames - 1600; ++i)
    worst = std::max(worst, std::abs(static_cast<double>(got[3 * i]) - tone[i] / 32768.0));
  EXPECT_LT(worst, 2e-3);
}

TEST(CaptureThroughAlsa, MissingDeviceLeavesItsSeatSilentWithAClearMessage) {
  VirtualAlsa alsa;
  alsa.add_device("mesen_mic_a", 1, 48000, test_pattern(4800, 5));
  alsa.write_config();
  CaptureConfig config = CaptureConfig::device_per_seat({CaptureDevice::named("mesen_mic_a"),
                                                         CaptureDevice::named("mesen_no_such_mic")});
  config.retry_interval_s = 2;
  AudioCapture capture(config, 10.0);

  EXPECT_EQ(capture.status(0).state, SeatState::Running) << capture.status(0).message;
  const SeatStatus& missing = capture.status(1);
  EXPECT_EQ(missing.state, SeatState::NoDevice);
  EXPECT_EQ(missing.device, "'mesen_no_such_mic'");
  EXPECT_THAT(missing.message, AllOf(HasSubstr("seat 1: input device 'mesen_no_such_mic': not found"),
                                     HasSubstr("plug it in, or correct the name"), HasSubstr("`mesen audio-devices`"),
                                     HasSubstr("silent"), HasSubstr("every 2 s")));
  EXPECT_DOUBLE_EQ(missing.retry_at_s, 12.0);
  std::vector<float> frame(480);
  EXPECT_FALSE(capture.read(1, frame));

  capture.update(11.0);
  EXPECT_DOUBLE_EQ(capture.status(1).retry_at_s, 12.0);  // not due yet
  capture.update(12.0);
  EXPECT_EQ(capture.status(1).state, SeatState::NoDevice);
  EXPECT_DOUBLE_EQ(capture.status(1).retry_at_s, 14.0);  // tried, and scheduled again
  EXPECT_FALSE(capture.read(1, frame));
  // The other seat went on.
  std::vector<float> got;
  ASSERT_TRUE(eventually([&] {
    drain(capture, 0, got);
    return !got.empty();
  }));
  EXPECT_EQ(capture.status(0).state, SeatState::Running);
  EXPECT_FALSE(capture.read(5, frame));  // no such seat: no frame, no crash
}

TEST(CaptureThroughAlsa, UnsupportedRateIsRefusedWithTheRemedy) {
  VirtualAlsa alsa;
  alsa.add_device("mesen_mic_a", 1, 48000, test_pattern(4800, 6));
  alsa.write_config();
  // ALSA's plug plugin runs from 4000 Hz up (SND_PCM_PLUGIN_RATE_MIN); 1000 Hz is out of reach.
  AudioCapture capture(CaptureConfig::one_device(CaptureDevice::named("mesen_mic_a", 1000), 1), 0.0);
  const SeatStatus& s = capture.status(0);
  EXPECT_EQ(s.state, SeatState::DeviceRefused);
  EXPECT_EQ(s.device, "mesen_mic_a");
  EXPECT_THAT(s.message, AllOf(HasSubstr("input device 'mesen_mic_a': cannot capture at 1000 Hz"),
                               HasSubstr("its default rate is 48000 Hz"), HasSubstr("set the device's rate to 0")));
  std::vector<float> frame(480);
  EXPECT_FALSE(capture.read(0, frame));
  capture.update(5.0);  // retried, refused again, still no crash
  EXPECT_EQ(capture.status(0).state, SeatState::DeviceRefused);
}

TEST(CaptureThroughAlsa, DeviceThatAppearsLaterIsOpenedAtARetry) {
  VirtualAlsa alsa;
  alsa.add_device("mesen_mic_a", 1, 48000, test_pattern(48000, 7));
  alsa.write_config();
  CaptureConfig config = CaptureConfig::device_per_seat({CaptureDevice::named("mesen_mic_a"),
                                                         CaptureDevice::named("mesen_mic_late")});
  config.retry_interval_s = 1;
  config.buffer_s = 2;
  AudioCapture capture(config, 0.0);
  ASSERT_EQ(capture.status(0).state, SeatState::Running) << capture.status(0).message;
  ASSERT_EQ(capture.status(1).state, SeatState::NoDevice);

  // Plugged in: the ALSA configuration gains the device (for hardware, /dev/snd gains nodes).
  const std::vector<std::int16_t> late = test_pattern(24000, 8);
  alsa.add_device("mesen_mic_late", 1, 48000, late);
  alsa.write_config();
  capture.update(0.5);
  EXPECT_EQ(capture.status(1).state, SeatState::NoDevice);  // not due before 1 s
  capture.update(1.0);
  ASSERT_EQ(capture.status(1).state, SeatState::Running) << capture.status(1).message;
  EXPECT_EQ(capture.status(1).device, "mesen_mic_late");
  EXPECT_TRUE(capture.status(1).message.empty());
  EXPECT_EQ(capture.status(0).state, SeatState::Running);  // reopened with the rest

  std::vector<float> got;
  ASSERT_TRUE(eventually([&] {
    drain(capture, 1, got);
    return got.size() >= late.size() + 4800;
  }));
  EXPECT_GE(find_exact(got, as_float(late), 4800), 0) << "seat 1 should hold the late device's file";
}

TEST(CaptureThroughAlsa, DeviceThatStopsDeliveringGoesSilentThenComesBack) {
  VirtualAlsa alsa;
  const auto fifo = alsa.add_fifo_device("mesen_mic_fifo", 1, 48000);
  alsa.write_config();
  FifoWriter writer(fifo);  // before any reader, so opening the device never blocks
  ASSERT_EQ(writer.write_some(std::vector<std::int16_t>(4800, 1000)), 4800u);  // 0.1 s, then nothing

  // This test passes the real elapsed time: stall detection must see the callbacks truly stop,
  // not a test loop outrunning them.
  const auto start = std::chrono::steady_clock::now();
  auto now_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  CaptureConfig config = CaptureConfig::one_device(CaptureDevice::named("mesen_mic_fifo"), 1);
  config.stall_timeout_s = 0.3;
  config.retry_interval_s = 0.5;
  auto capture = std::make_unique<AudioCapture>(config, now_s());
  ASSERT_EQ(capture->status(0).state, SeatState::Running) << capture->status(0).message;

  std::vector<float> got;
  ASSERT_TRUE(eventually([&] {
    drain(*capture, 0, got);
    capture->update(now_s());
    return capture->status(0).state == SeatState::DeviceLost;
  }));
  drain(*capture, 0, got);
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front(), 1000.0f / 32768.0f);
  EXPECT_THAT(capture->status(0).message,
              AllOf(HasSubstr("seat 0: input device 'mesen_mic_fifo': no audio for"), HasSubstr("unplugged"),
                    HasSubstr("silent"), HasSubstr("tries again every 0.5 s")));
  std::vector<float> frame(480);
  EXPECT_FALSE(capture->read(0, frame));  // silent

  // The device returns: audio flows again, from now until the capture is gone.
  std::atomic<bool> stop{false};
  std::thread feeder([&] {
    const std::vector<std::int16_t> block(2048, 2000);
    while (!stop.load()) {
      if (writer.write_some(block) == 0) std::this_thread::yield();  // the FIFO is full
    }
  });
  bool back = false;
  const bool resumed = eventually([&] {
    capture->update(now_s());
    got.clear();
    drain(*capture, 0, got);
    back = capture->status(0).state == SeatState::Running &&
           std::find(got.begin(), got.end(), 2000.0f / 32768.0f) != got.end();
    return back;
  });
  const SeatStatus status = capture->status(0);
  // The capture closes its stream while the feeder still writes: a reader blocked on an empty
  // FIFO could not be cancelled (PortAudio's thread disables cancellation around its callback).
  capture.reset();
  stop = true;
  feeder.join();
  EXPECT_TRUE(resumed) << to_string(status.state) << ": " << status.message;
  EXPECT_TRUE(status.message.empty());
}
