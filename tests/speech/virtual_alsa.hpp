// ALSA capture devices that need no hardware and no daemon, so that tests drive the real PortAudio
// capture path: ALSA's `file` plugin, whose `infile` supplies the captured samples (raw 16-bit
// little-endian), over a `null` slave, behind a `plug` that fixes the format, rate and channel
// count the file holds. ALSA_CONFIG_PATH (alsa.conf, then this file) selects them for the process,
// and HOME points at the test's folder, so that a developer's ~/.asoundrc stays out.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mesen::test {

class VirtualAlsa {
 public:
  VirtualAlsa();   // a fresh folder; sets ALSA_CONFIG_PATH and HOME
  ~VirtualAlsa();  // puts them back, removes the folder
  VirtualAlsa(const VirtualAlsa&) = delete;
  VirtualAlsa& operator=(const VirtualAlsa&) = delete;

  // Capture device `name`: `samples` (interleaved, `channels` per frame) at rate_hz, then whatever
  // the plugin makes of the end of the file (not silence: don't compare past it).
  void add_device(const std::string& name, int channels, int rate_hz, const std::vector<std::int16_t>& samples);
  // Capture device `name` reading a FIFO: it delivers what is written into the FIFO and, like a
  // device that was unplugged, nothing at all (its callbacks stop) while the FIFO is empty.
  std::filesystem::path add_fifo_device(const std::string& name, int channels, int rate_hz);
  // Writes the devices added so far as a new file renamed over the old one: alsa-lib (and the
  // capture's device watch) see a changed file.
  void write_config();

 private:
  void add_pcm(const std::string& name, int channels, int rate_hz, const std::filesystem::path& infile);
  std::filesystem::path dir_;
  std::string pcms_;
  std::optional<std::string> old_config_path_, old_home_;
};

// A FIFO's writing end, opened before any reader (O_RDWR: opening never blocks, and the readers
// never see end-of-file) and non-blocking.
class FifoWriter {
 public:
  explicit FifoWriter(const std::filesystem::path& fifo);
  ~FifoWriter();
  FifoWriter(const FifoWriter&) = delete;
  FifoWriter& operator=(const FifoWriter&) = delete;
  // Writes what the FIFO takes now; returns the number of samples written.
  std::size_t write_some(const std::vector<std::int16_t>& samples);

 private:
  int fd_ = -1;
};

// A known 16-bit sequence without repeats over its first 65536 values: a linear congruential
// generator modulo 2^16 with a − 1 divisible by 4 and c odd has the full period (Knuth, TAOCP
// vol. 2, §3.2.1.2, Theorem A). Each `seed` picks another multiplier, so another sequence.
std::vector<std::int16_t> test_pattern(std::size_t count, std::uint32_t seed);

}  // namespace mesen::test
