// Picking a seat's device from PortAudio's list, and configurations refused before any device
// is touched: the messages name the device, what is wrong and what to do.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mesen/speech/capture.hpp"

using namespace mesen::speech;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

const std::vector<InputDeviceInfo> kDevices = {
    {0, "HDA Intel PCH: ALC892 Analog (hw:0,0)", "ALSA", 2, 44100},
    {3, "Scarlett 2i2 USB: Audio (hw:1,0)", "ALSA", 2, 48000},
    {4, "USB PnP Sound Device: Audio (hw:2,0)", "ALSA", 1, 48000},
    {7, "default", "ALSA", 32, 48000},
};

}  // namespace

TEST(FindInputDevice, PartOfTheNameInAnyCase) {
  const DeviceMatch m = find_input_device(kDevices, CaptureDevice::named("scarlett"), 2);
  ASSERT_TRUE(m.device) << m.error;
  EXPECT_EQ(m.device->index, 3);
}

TEST(FindInputDevice, AnExactNameWinsOverPartialOnes) {
  // "mic" is part of both names and all of one (ALSA lists a plugin and its raw slave like this).
  const std::vector<InputDeviceInfo> both = {{1, "mic_raw", "ALSA", 1, 48000}, {2, "Mic", "ALSA", 1, 48000}};
  const DeviceMatch exact = find_input_device(both, CaptureDevice::named("mic"), 1);
  ASSERT_TRUE(exact.device) << exact.error;
  EXPECT_EQ(exact.device->index, 2);
}

TEST(FindInputDevice, AnAmbiguousNameListsTheCandidates) {
  const DeviceMatch m = find_input_device(kDevices, CaptureDevice::named("USB"), 1);
  EXPECT_FALSE(m.device);
  EXPECT_TRUE(m.listed);
  EXPECT_THAT(m.error, AllOf(HasSubstr("'USB'"), HasSubstr("2 devices"), HasSubstr("#3 'Scarlett"),
                             HasSubstr("#4 'USB PnP"), HasSubstr("more of the name, or the index")));
}

TEST(FindInputDevice, MissingNameSaysHowToFindOne) {
  const DeviceMatch m = find_input_device(kDevices, CaptureDevice::named("Zoom H6"), 1);
  EXPECT_FALSE(m.device);
  EXPECT_FALSE(m.listed);
  EXPECT_THAT(m.error, AllOf(HasSubstr("'Zoom H6'"), HasSubstr("not found"), HasSubstr("plug it in"),
                             HasSubstr("`mesen audio-devices` lists the 4 input devices")));
}

TEST(FindInputDevice, ByIndex) {
  const DeviceMatch m = find_input_device(kDevices, CaptureDevice::at_index(4), 1);
  ASSERT_TRUE(m.device) << m.error;
  EXPECT_EQ(m.device->name, "USB PnP Sound Device: Audio (hw:2,0)");
  const DeviceMatch none = find_input_device(kDevices, CaptureDevice::at_index(5), 1);
  EXPECT_FALSE(none.device);
  EXPECT_FALSE(none.listed);
  EXPECT_THAT(none.error, AllOf(HasSubstr("#5"), HasSubstr("no input device with that index")));
}

TEST(FindInputDevice, TooFewChannels) {
  const DeviceMatch m = find_input_device(kDevices, CaptureDevice::named("PnP"), 2);
  EXPECT_FALSE(m.device);
  EXPECT_TRUE(m.listed);
  EXPECT_THAT(m.error, AllOf(HasSubstr("'USB PnP Sound Device: Audio (hw:2,0)'"), HasSubstr("1 input channel,"),
                             HasSubstr("channel 1 (counting from 0)")));
}

TEST(CaptureConfig, TheTwoWirings) {
  const CaptureConfig shared = CaptureConfig::one_device(CaptureDevice::named("Scarlett"), 2);
  ASSERT_EQ(shared.seats.size(), 2u);
  EXPECT_EQ(shared.seats[1].device.name, "Scarlett");
  EXPECT_EQ(shared.seats[1].channel, 1);
  const CaptureConfig apart =
      CaptureConfig::device_per_seat({CaptureDevice::named("USB PnP"), CaptureDevice::at_index(0)});
  ASSERT_EQ(apart.seats.size(), 2u);
  EXPECT_EQ(apart.seats[1].device.index, 0);
  EXPECT_EQ(apart.seats[1].channel, 0);
}

namespace {

std::string refusal(const CaptureConfig& config) {
  try {
    AudioCapture capture(config, 0.0);
  } catch (const CaptureError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(CaptureConfig, ConfigurationsThatCannotWorkAreRefusedUpFront) {
  EXPECT_THAT(refusal(CaptureConfig{}), HasSubstr("no seats"));
  CaptureConfig rate = CaptureConfig::one_device(CaptureDevice::named("x"), 1);
  rate.rate_hz = 44110;
  EXPECT_THAT(refusal(rate), AllOf(HasSubstr("44110 Hz"), HasSubstr("multiple of 100")));
  CaptureConfig unnamed = CaptureConfig::one_device(CaptureDevice{}, 1);
  EXPECT_THAT(refusal(unnamed), AllOf(HasSubstr("seat 0"), HasSubstr("no device named")));
  CaptureConfig twice = CaptureConfig::one_device(CaptureDevice::named("x"), 2);
  twice.seats[1].channel = 0;
  EXPECT_THAT(refusal(twice), AllOf(HasSubstr("seats 0 and 1 both take channel 0"), HasSubstr("'x'")));
  CaptureConfig rates = CaptureConfig::one_device(CaptureDevice::named("x"), 2);
  rates.seats[1].device.rate_hz = 44100;
  EXPECT_THAT(refusal(rates), HasSubstr("different rates"));
  CaptureConfig negative = CaptureConfig::one_device(CaptureDevice::named("x"), 1);
  negative.seats[0].channel = -1;
  EXPECT_THAT(refusal(negative), HasSubstr("channel -1"));
  CaptureConfig timing = CaptureConfig::one_device(CaptureDevice::named("x"), 1);
  timing.retry_interval_s = 0;
  EXPECT_THAT(refusal(timing), HasSubstr("retry interval 0 s"));
}
