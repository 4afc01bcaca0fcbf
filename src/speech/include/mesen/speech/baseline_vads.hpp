// The two anchors mesen's detector is measured against in `vad-eval` (issue 3): WebRTC's VAD
// run on each channel alone, and the auto-switchers' rule "loudest channel wins".
#pragma once

#include "mesen/speech/audio_clip.hpp"
#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech {

// webrtc-audio-processing's VoiceDetection (the WebRTC VAD), one instance per channel, at its
// default likelihood, on 10 ms frames (resampled to 16 kHz when the clip's rate is not one
// it takes).
VoiceActivity webrtc_vad(const AudioClip& clip);

struct LoudestChannelRule {
  double over_floor_db = 12.0;
  double over_others_db = 3.0;
  double hangover_s = 0.2;
};
VoiceActivity loudest_channel_wins(const AudioClip& clip, const LoudestChannelRule& rule = {});

}  // namespace mesen::speech
