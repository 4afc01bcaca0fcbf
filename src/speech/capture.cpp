// AudioCapture: seats grouped into one stream per device, each stream watched (stopped, stalled),
// and silent seats retried at the caller's times; PortAudio is restarted to find a device that was
// missing, but only when the machine's devices may have changed or nothing else would be disturbed.
#include "mesen/speech/capture.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "capture_portaudio.hpp"
#include "mesen/speech/capture_framer.hpp"
#include "mesen/speech/capture_ring.hpp"

namespace mesen::speech {
namespace {

// The seats that capture from one device, and the stream that serves them.
struct Group {
  CaptureDevice device;
  std::vector<int> seats;     // route r: seat seats[r] takes channel channels[r]
  std::vector<int> channels;
  int channels_needed = 1;
  std::optional<detail::InputStream> stream;
  bool stalled = false;       // stream open but delivering nothing; kept until the retry, in case it resumes
  int device_index = -1;      // while the stream is open
  std::string device_name;    // once found
  std::uint64_t frames_seen = 0;
  double progress_at_s = 0;   // when frames_seen last changed
  double retry_at_s = 0;
};

struct Seat {
  std::unique_ptr<SampleRing> ring;
  std::optional<CaptureFramer> framer;  // from the first open on
  std::vector<float> scratch;           // ring → framer, 10 ms at the device rate
  std::uint64_t dropped_before = 0;     // by streams already closed
  SeatStatus status;
};

std::string seat_list(const std::vector<int>& seats) {
  return fmt::format("seat{} {}", seats.size() == 1 ? "" : "s", fmt::join(seats, ", "));
}

void validate(const CaptureConfig& c) {
  if (c.seats.empty()) throw CaptureError("audio capture: no seats are configured; give each seat a device and channel");
  if (c.rate_hz < 8000 || c.rate_hz > 192000 || c.rate_hz % 100 != 0)
    throw CaptureError(fmt::format("audio capture: rate {} Hz; use a multiple of 100 Hz from 8000 to 192000 (48000 is usual)",
                                   c.rate_hz));
  if (!(c.retry_interval_s > 0) || !(c.stall_timeout_s > 0) || !(c.buffer_s >= 0.02))
    throw CaptureError(fmt::format("audio capture: retry interval {} s, stall timeout {} s, buffer {} s; the first two "
                                   "must be positive and the buffer at least 0.02 s",
                                   c.retry_interval_s, c.stall_timeout_s, c.buffer_s));
  for (std::size_t k = 0; k < c.seats.size(); ++k) {
    const SeatSource& s = c.seats[k];
    if (s.device.index < 0 && s.device.name.empty())
      throw CaptureError(fmt::format("audio capture, seat {}: no device named; give its name (or part of it) or its "
                                     "index from `mesen audio-devices`", k));
    if (s.device.rate_hz < 0 || s.channel < 0)
      throw CaptureError(fmt::format("audio capture, seat {}: rate {} Hz, channel {}; neither can be negative (rate 0 "
                                     "picks one the device supports)", k, s.device.rate_hz, s.channel));
    for (std::size_t j = 0; j < k; ++j) {
      const SeatSource& o = c.seats[j];
      if (o.device.name != s.device.name || o.device.index != s.device.index) continue;
      if (o.device.rate_hz != s.device.rate_hz)
        throw CaptureError(fmt::format("audio capture: seats {} and {} name device {} at different rates ({} and {} Hz); "
                                       "a device runs at one rate", j, k, s.device.describe(), o.device.rate_hz,
                                       s.device.rate_hz));
      if (o.channel == s.channel)
        throw CaptureError(fmt::format("audio capture: seats {} and {} both take channel {} of device {}; give each "
                                       "seat its own channel", j, k, s.channel, s.device.describe()));
    }
  }
}

}  // namespace

std::string_view to_string(SeatState state) {
  switch (state) {
    case SeatState::Running: return "running";
    case SeatState::NoDevice: return "no device";
    case SeatState::DeviceRefused: return "device refused";
    case SeatState::DeviceLost: return "device lost";
  }
  return "?";
}

CaptureConfig CaptureConfig::one_device(CaptureDevice device, int seats) {
  CaptureConfig config;
  for (int k = 0; k < seats; ++k) config.seats.push_back({device, k});
  return config;
}

CaptureConfig CaptureConfig::device_per_seat(std::vector<CaptureDevice> devices) {
  CaptureConfig config;
  for (CaptureDevice& d : devices) config.seats.push_back({std::move(d), 0});
  return config;
}

// Members in this order so that streams close before the session ends and the rings they fill go.
struct AudioCapture::Impl {
  const CaptureConfig& config;
  std::vector<Seat> seats;
  std::optional<detail::PortAudioSession> session;
  std::vector<InputDeviceInfo> devices;  // as the session listed them
  std::string fingerprint;               // of the machine's devices when the session started
  std::vector<Group> groups;

  explicit Impl(const CaptureConfig& c) : config(c), seats(c.seats.size()) {
    for (std::size_t k = 0; k < c.seats.size(); ++k) {
      const SeatSource& source = c.seats[k];
      auto same = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.device == source.device; });
      if (same == groups.end()) {
        groups.push_back({});
        same = groups.end() - 1;
        same->device = source.device;
      }
      same->seats.push_back(static_cast<int>(k));
      same->channels.push_back(source.channel);
      same->channels_needed = std::max(same->channels_needed, source.channel + 1);
      seats[k].status.device = source.device.describe();
    }
  }

  void start_session() {
    fingerprint = detail::device_fingerprint();  // before: a change during the start shows up later
    session.emplace();
    devices = session->input_devices();
  }

  bool running(const Group& g) const { return g.stream && !g.stalled; }

  void close_stream(Group& g) {
    if (!g.stream) return;
    for (std::size_t r = 0; r < g.seats.size(); ++r) seats[g.seats[r]].dropped_before += g.stream->dropped(r);
    g.stream.reset();
    g.stalled = false;
  }

  void set_down(Group& g, SeatState state, const std::string& problem, double now_s) {
    g.retry_at_s = now_s + config.retry_interval_s;
    for (int k : g.seats) {
      SeatStatus& s = seats[k].status;
      s.state = state;
      s.device = g.device_name.empty() ? g.device.describe() : g.device_name;
      s.device_rate_hz = 0;
      s.retry_at_s = g.retry_at_s;
      s.message = fmt::format("{}: {}; the seat stays silent, and mesen tries again every {:g} s", seat_list(g.seats),
                              problem, config.retry_interval_s);
    }
  }

  // Readies the group's seats for a stream at rate_hz and returns where its channels go. No
  // stream fills these rings now: they can be replaced or emptied.
  std::vector<detail::StreamRoute> prepare_seats(const Group& g, int rate_hz) {
    std::vector<detail::StreamRoute> routes;
    const auto ring_samples = static_cast<std::size_t>(std::ceil(config.buffer_s * rate_hz));
    for (std::size_t r = 0; r < g.seats.size(); ++r) {
      Seat& seat = seats[g.seats[r]];
      if (!seat.ring || seat.ring->capacity() != ring_samples) seat.ring = std::make_unique<SampleRing>(ring_samples);
      seat.ring->clear();
      seat.framer.emplace(rate_hz, config.rate_hz);
      seat.scratch.resize(static_cast<std::size_t>(std::max(1, rate_hz / 100)));
      routes.push_back({seat.ring.get(), g.channels[r]});
    }
    return routes;
  }

  void open(Group& g, double now_s) {
    close_stream(g);
    if (!session->ok()) {
      set_down(g, SeatState::DeviceRefused,
               fmt::format("PortAudio could not start ({}); check the sound system with `mesen audio-devices`",
                           session->error()), now_s);
      return;
    }
    DeviceMatch match = find_input_device(devices, g.device, g.channels_needed);
    if (!match.device) {
      set_down(g, match.listed ? SeatState::DeviceRefused : SeatState::NoDevice, match.error, now_s);
      return;
    }
    const InputDeviceInfo& d = *match.device;
    g.device_name = d.name;
    for (const Group& other : groups)
      if (&other != &g && other.stream && other.device_index == d.index) {
        set_down(g, SeatState::DeviceRefused,
                 fmt::format("input device '{}': already captured for {} under another name; name it the same way "
                             "for every seat that uses it", d.name, seat_list(other.seats)), now_s);
        return;
      }
    // The configured rate; or, left to us, the show's rate and failing that the device's own.
    const int default_hz = static_cast<int>(std::lround(d.default_rate_hz));
    std::vector<int> rates = {g.device.rate_hz > 0 ? g.device.rate_hz : config.rate_hz};
    if (g.device.rate_hz == 0 && default_hz > 0 && default_hz != config.rate_hz) rates.push_back(default_hz);
    detail::StreamOpening opening;
    int rate_hz = 0;
    for (int r : rates) {
      rate_hz = r;
      // A rate other than the one the device reports it runs at is asked about first: the answer
      // is quiet (a refused Pa_OpenStream prints PortAudio's trace) and every retry asks again.
      if (r != default_hz) {
        opening.error = session->check_format(d.index, g.channels_needed, r);
        opening.rate_refused = !opening.error.empty();
        if (opening.rate_refused) continue;
      }
      opening = detail::InputStream::open(*session, d.index, g.channels_needed, r, prepare_seats(g, r));
      if (opening.stream || !opening.rate_refused) break;
    }
    if (!opening.stream) {
      std::string problem;
      if (!opening.rate_refused)
        problem = fmt::format("input device '{}': would not open ({}); is another program using it?", d.name,
                              opening.error);
      else if (g.device.rate_hz > 0)
        problem = fmt::format("input device '{}': cannot capture at {} Hz ({}); its default rate is {} Hz: set the "
                              "device's rate to 0 (automatic) or to one it supports", d.name, g.device.rate_hz,
                              opening.error, default_hz);
      else
        problem = fmt::format("input device '{}': cannot capture at {} Hz nor at its default {} Hz ({}); check its "
                              "settings, or name its rate", d.name, config.rate_hz, default_hz, opening.error);
      set_down(g, SeatState::DeviceRefused, problem, now_s);
      return;
    }
    g.stream = std::move(opening.stream);
    g.device_index = d.index;
    g.frames_seen = 0;
    g.progress_at_s = now_s;
    for (int k : g.seats) {
      SeatStatus& s = seats[k].status;
      s.state = SeatState::Running;
      s.device = d.name;
      s.device_rate_hz = rate_hz;
      s.message.clear();
      s.retry_at_s = 0;
    }
  }

  void watch(Group& g, double now_s) {
    if (!g.stream) return;
    if (!g.stream->active()) {
      close_stream(g);
      set_down(g, SeatState::DeviceLost,
               fmt::format("input device '{}': its stream stopped (unplugged, or a driver error)", g.device_name),
               now_s);
      return;
    }
    const std::uint64_t frames = g.stream->frames_delivered();
    if (frames != g.frames_seen) {
      g.frames_seen = frames;
      g.progress_at_s = now_s;
      if (g.stalled) {  // it came back by itself
        g.stalled = false;
        for (int k : g.seats) {
          seats[k].status.state = SeatState::Running;
          seats[k].status.message.clear();
        }
      }
    } else if (!g.stalled && now_s - g.progress_at_s >= config.stall_timeout_s) {
      g.stalled = true;
      set_down(g, SeatState::DeviceLost,
               fmt::format("input device '{}': no audio for {:g} s (unplugged, or its driver stopped)", g.device_name,
                           now_s - g.progress_at_s),
               now_s);
    }
    for (std::size_t r = 0; r < g.seats.size(); ++r) {
      Seat& seat = seats[g.seats[r]];
      seat.status.dropped_samples = seat.dropped_before + g.stream->dropped(r);
    }
  }

  void update(double now_s) {
    for (Group& g : groups) watch(g, now_s);
    std::vector<Group*> due;
    for (Group& g : groups)
      if (!running(g) && now_s >= g.retry_at_s) due.push_back(&g);
    if (due.empty()) return;
    // A device missing from the session's list can only appear in a new session, which restarts
    // every stream: do that when nothing runs, or when the machine's devices may have changed.
    const bool unlisted = std::any_of(due.begin(), due.end(), [&](const Group* g) {
      return !session->ok() || !find_input_device(devices, g->device, g->channels_needed).device;
    });
    const bool none_running = std::none_of(groups.begin(), groups.end(), [&](const Group& g) { return running(g); });
    if (unlisted && (none_running || !session->ok() || detail::device_fingerprint() != fingerprint)) {
      for (Group& g : groups) close_stream(g);
      session.reset();
      start_session();
      for (Group& g : groups) open(g, now_s);
      return;
    }
    for (Group* g : due) open(*g, now_s);
  }
};

AudioCapture::AudioCapture(CaptureConfig config, double now_s) : config_(std::move(config)) {
  validate(config_);
  impl_ = std::make_unique<Impl>(config_);
  impl_->start_session();
  for (Group& g : impl_->groups) impl_->open(g, now_s);
}

AudioCapture::~AudioCapture() = default;

void AudioCapture::update(double now_s) { impl_->update(now_s); }

bool AudioCapture::read(int seat, std::span<float> frame) {
  if (seat < 0 || seat >= seat_count()) return false;
  Seat& s = impl_->seats[seat];
  if (!s.framer || !s.ring) return false;
  while (!s.framer->has_frame()) {
    const std::size_t n = s.ring->read(s.scratch);
    if (n == 0) break;
    s.framer->push(std::span<const float>(s.scratch.data(), n));
  }
  return s.framer->pop(frame);
}

int AudioCapture::seat_count() const { return static_cast<int>(impl_->seats.size()); }

const SeatStatus& AudioCapture::status(int seat) const { return impl_->seats.at(seat).status; }

}  // namespace mesen::speech
