// PortAudio sessions and input streams, and the real-time callback (see capture_portaudio.hpp).
#include "capture_portaudio.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <span>
#include <utility>

#include <alsa/asoundlib.h>
#include <fmt/format.h>
#include <jack/jack.h>
#include <portaudio.h>

namespace mesen::speech::detail {
namespace {

void quiet_alsa(const char*, int, const char*, int, const char*, ...) {}
void quiet_jack(const char*) {}

void silence_library_chatter() {
  static std::once_flag once;
  std::call_once(once, [] {
    snd_lib_error_set_handler(quiet_alsa);
    jack_set_error_function(quiet_jack);
    jack_set_info_function(quiet_jack);
  });
}

std::string pa_reason(PaError error) {
  if (error == paUnanticipatedHostError) {
    const PaHostErrorInfo* host = Pa_GetLastHostErrorInfo();
    if (host && host->errorText && *host->errorText) return fmt::format("{} ({})", Pa_GetErrorText(error), host->errorText);
  }
  return Pa_GetErrorText(error);
}

PaStreamParameters input_parameters(int device_index, int channels) {
  PaStreamParameters p{};
  p.device = device_index;
  p.channelCount = channels;
  p.sampleFormat = paInt16;
  const PaDeviceInfo* info = Pa_GetDeviceInfo(device_index);
  p.suggestedLatency = info ? info->defaultLowInputLatency : 0.02;
  p.hostApiSpecificStreamInfo = nullptr;
  return p;
}

// The real-time thread: no locks, no allocation, no I/O. Channel route.channel of each
// interleaved frame becomes one float sample of that route's seat (x / 32768: every 16-bit value
// exactly, full scale at ±1).
int on_input(const void* input, void*, unsigned long frames, const PaStreamCallbackTimeInfo*, PaStreamCallbackFlags,
             void* user) {
  auto& context = *static_cast<StreamContext*>(user);
  const auto* in = static_cast<const std::int16_t*>(input);
  const std::size_t channels = static_cast<std::size_t>(context.channels);
  for (std::size_t r = 0; r < context.routes.size(); ++r) {
    const StreamRoute& route = context.routes[r];
    std::uint64_t dropped = 0;
    for (std::size_t done = 0; done < frames;) {
      const std::size_t n = std::min<std::size_t>(frames - done, context.scratch.size());
      for (std::size_t i = 0; i < n; ++i)
        context.scratch[i] = in ? static_cast<float>(in[(done + i) * channels + route.channel]) / 32768.0f : 0.0f;
      dropped += n - route.ring->write(std::span<const float>(context.scratch.data(), n));
      done += n;
    }
    if (dropped) context.dropped[r].fetch_add(dropped, std::memory_order_relaxed);
  }
  context.frames.fetch_add(frames, std::memory_order_release);
  return paContinue;
}

}  // namespace

PortAudioSession::PortAudioSession() {
  silence_library_chatter();
  const PaError result = Pa_Initialize();
  if (result != paNoError) {
    error_ = pa_reason(result);
    if (error_.empty()) error_ = "unknown error";
  }
}

PortAudioSession::~PortAudioSession() {
  if (ok()) Pa_Terminate();
}

std::vector<InputDeviceInfo> PortAudioSession::input_devices() const {
  std::vector<InputDeviceInfo> devices;
  if (!ok()) return devices;
  const PaDeviceIndex count = Pa_GetDeviceCount();
  for (PaDeviceIndex i = 0; i < count; ++i) {
    const PaDeviceInfo* info = Pa_GetDeviceInfo(i);
    if (!info || info->maxInputChannels <= 0) continue;
    const PaHostApiInfo* api = Pa_GetHostApiInfo(info->hostApi);
    devices.push_back({i, info->name ? info->name : "", api && api->name ? api->name : "?", info->maxInputChannels,
                       info->defaultSampleRate});
  }
  return devices;
}

std::string PortAudioSession::check_format(int device_index, int channels, int rate_hz) const {
  if (!ok()) return error_;
  const PaStreamParameters p = input_parameters(device_index, channels);
  const PaError result = Pa_IsFormatSupported(&p, nullptr, rate_hz);
  return result == paFormatIsSupported ? std::string() : pa_reason(result);
}

StreamOpening InputStream::open(const PortAudioSession& session, int device_index, int channels, int rate_hz,
                                std::vector<StreamRoute> routes) {
  StreamOpening opening;
  if (!session.ok()) {
    opening.error = session.error();
    return opening;
  }
  const unsigned long frames_per_buffer = static_cast<unsigned long>(std::max(1, rate_hz / 100));  // 10 ms
  auto context = std::make_unique<StreamContext>();
  context->channels = channels;
  context->scratch.resize(frames_per_buffer);
  context->dropped = std::vector<std::atomic<std::uint64_t>>(routes.size());
  context->routes = std::move(routes);
  const PaStreamParameters p = input_parameters(device_index, channels);
  PaStream* stream = nullptr;
  // Dither off: the samples as the device made them, no noise added where PortAudio converts.
  PaError result = Pa_OpenStream(&stream, &p, nullptr, rate_hz, frames_per_buffer, paDitherOff, on_input, context.get());
  if (result != paNoError) {
    opening.error = fmt::format("Pa_OpenStream: {}", pa_reason(result));
    opening.rate_refused = result == paInvalidSampleRate;
    return opening;
  }
  InputStream opened(stream, std::move(context));  // closes it if starting fails
  result = Pa_StartStream(stream);
  if (result != paNoError) {
    opening.error = fmt::format("Pa_StartStream: {}", pa_reason(result));
    return opening;
  }
  opening.stream = std::move(opened);
  return opening;
}

InputStream::InputStream(void* stream, std::unique_ptr<StreamContext> context)
    : stream_(stream), context_(std::move(context)) {}

InputStream::~InputStream() { close(); }

InputStream::InputStream(InputStream&& other) noexcept
    : stream_(std::exchange(other.stream_, nullptr)), context_(std::move(other.context_)) {}

InputStream& InputStream::operator=(InputStream&& other) noexcept {
  if (this != &other) {
    close();
    stream_ = std::exchange(other.stream_, nullptr);
    context_ = std::move(other.context_);
  }
  return *this;
}

void InputStream::close() {
  if (!stream_) return;
  // Abort rather than stop: nothing captured after this moment is wanted. A stream whose thread
  // already ended reports paStreamIsStopped here, which is fine.
  Pa_AbortStream(stream_);
  Pa_CloseStream(stream_);
  stream_ = nullptr;
}

bool InputStream::active() const { return stream_ && Pa_IsStreamActive(stream_) == 1; }

}  // namespace mesen::speech::detail
