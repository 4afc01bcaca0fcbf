// Temporary ALSA configurations with file-fed capture devices (see virtual_alsa.hpp).
#include "virtual_alsa.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace mesen::test {
namespace {

std::optional<std::string> get_env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

void restore_env(const char* name, const std::optional<std::string>& value) {
  if (value) ::setenv(name, value->c_str(), 1);
  else ::unsetenv(name);
}

}  // namespace

VirtualAlsa::VirtualAlsa() : old_config_path_(get_env("ALSA_CONFIG_PATH")), old_home_(get_env("HOME")) {
  std::string dir = (std::filesystem::temp_directory_path() / "mesen-alsa-XXXXXX").string();
  if (!::mkdtemp(dir.data())) throw std::runtime_error("VirtualAlsa: cannot make a temporary folder");
  dir_ = dir;
  write_config();
  const std::filesystem::path system_config = "/usr/share/alsa/alsa.conf";
  const std::string ours = (dir_ / "asoundrc").string();
  const std::string path = std::filesystem::exists(system_config) ? system_config.string() + ":" + ours : ours;
  ::setenv("ALSA_CONFIG_PATH", path.c_str(), 1);
  ::setenv("HOME", dir_.c_str(), 1);
}

VirtualAlsa::~VirtualAlsa() {
  restore_env("ALSA_CONFIG_PATH", old_config_path_);
  restore_env("HOME", old_home_);
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

void VirtualAlsa::add_pcm(const std::string& name, int channels, int rate_hz, const std::filesystem::path& infile) {
  // The file plugin reads `infile` in whatever format it is opened with; the plug in front fixes
  // that format. The client must ask for S16_LE at rate_hz and `channels`, so that the plug
  // converts nothing: alsa-lib 1.2.8's file plugin misplaces samples when a converting plugin
  // reads it, while PortAudio's own mmap reads of it are exact.
  pcms_ += fmt::format(
      "pcm.{0}_raw {{\n  type file\n  slave.pcm {{ type null }}\n  file \"/dev/null\"\n  infile \"{1}\"\n"
      "  format \"raw\"\n}}\n"
      "pcm.{0} {{\n  type plug\n  slave {{ pcm \"{0}_raw\" format S16_LE rate {2} channels {3} }}\n}}\n",
      name, infile.string(), rate_hz, channels);
}

void VirtualAlsa::add_device(const std::string& name, int channels, int rate_hz,
                             const std::vector<std::int16_t>& samples) {
  const std::filesystem::path infile = dir_ / (name + ".raw");
  std::ofstream out(infile, std::ios::binary);
  for (std::int16_t s : samples) {  // little-endian whatever the host
    const auto u = static_cast<std::uint16_t>(s);
    const char bytes[2] = {static_cast<char>(u & 0xff), static_cast<char>(u >> 8)};
    out.write(bytes, 2);
  }
  if (!out) throw std::runtime_error("VirtualAlsa: cannot write " + infile.string());
  add_pcm(name, channels, rate_hz, infile);
}

std::filesystem::path VirtualAlsa::add_fifo_device(const std::string& name, int channels, int rate_hz) {
  const std::filesystem::path fifo = dir_ / (name + ".fifo");
  if (::mkfifo(fifo.c_str(), 0600) != 0) throw std::runtime_error("VirtualAlsa: cannot make " + fifo.string());
  add_pcm(name, channels, rate_hz, fifo);
  return fifo;
}

void VirtualAlsa::write_config() {
  const std::filesystem::path next = dir_ / "asoundrc.next";
  {
    std::ofstream out(next);
    out << "# written by mesen's capture tests\n" << pcms_;
    if (!out) throw std::runtime_error("VirtualAlsa: cannot write " + next.string());
  }
  std::filesystem::rename(next, dir_ / "asoundrc");
}

FifoWriter::FifoWriter(const std::filesystem::path& fifo) : fd_(::open(fifo.c_str(), O_RDWR | O_NONBLOCK)) {
  if (fd_ < 0) throw std::runtime_error("FifoWriter: cannot open " + fifo.string());
}

FifoWriter::~FifoWriter() { ::close(fd_); }

std::size_t FifoWriter::write_some(const std::vector<std::int16_t>& samples) {
  static_assert(std::endian::native == std::endian::little, "the devices read S16_LE: write the bytes swapped");
  // Whole samples only: at most PIPE_BUF bytes a call, which a pipe takes whole or not at all.
  std::size_t done = 0;
  while (done < samples.size()) {
    const std::size_t n = std::min<std::size_t>(samples.size() - done, 2048);
    const ssize_t written = ::write(fd_, samples.data() + done, n * sizeof(std::int16_t));
    if (written <= 0) break;
    done += static_cast<std::size_t>(written) / sizeof(std::int16_t);
  }
  return done;
}

std::vector<std::int16_t> test_pattern(std::size_t count, std::uint32_t seed) {
  std::vector<std::int16_t> out(count);
  const std::uint32_t a = 25173u + 4u * seed;  // a − 1 divisible by 4 for every seed: full period
  std::uint32_t x = 0;
  for (std::int16_t& s : out) {
    x = (x * a + 13849u) & 0xffffu;
    s = static_cast<std::int16_t>(static_cast<std::int32_t>(x) - 32768);
  }
  return out;
}

}  // namespace mesen::test
