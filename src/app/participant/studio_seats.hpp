// A participant joined to a studio: the other seats as the studio sends them (each seat's state
// through a jitter buffer, its body solved from the world sample its own participant made, its
// face from the studio's gaze and voice), the performer's own gaze and mouth from the studio too,
// and the performer's tracking sent up every frame. A lost studio leaves the others held where
// they were and is connected to again every 2 s; the performer's own body never waits for it.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesen/avatar/model.hpp"
#include "mesen/net/enet_transport.hpp"
#include "mesen/net/jitter_buffer.hpp"
#include "mesen/show/body_solver.hpp"
#include "showlive/remote_seat.hpp"
#include "showlive/own_mic.hpp"
#include "participant/seat_source.hpp"

namespace mesen::app {

struct StudioLink {
  std::string host = "127.0.0.1";
  uint16_t port = 7480;
  std::string show = "mesen";
  std::string performer;
  uint8_t seat_wanted = net::kAnySeat;
  std::string secret;
  // The show on a virtual clock (mesen demo): the participant joins before its first frame, its
  // tracking carries its frame's show time, and each frame waits (at most 2 s) until the studio
  // has answered the frame before it, so the same show gives the same pictures.
  bool virtual_clock = false;
  std::optional<net::ImpairmentSpec> impairment;  // a bad network on purpose (fault tests)
};

class StudioSeats : public SeatSource {
 public:
  // now_us: the participant's steady clock (microseconds), for the network's timing.
  StudioSeats(StudioLink link, const std::vector<avatar::AvatarModel>& avatars, const std::vector<glm::mat4>& seats,
              std::function<int64_t()> now_us);
  void advance(double time_s) override;
  const gaze::GazeOutput* gaze(int seat) const override;
  const std::array<float, speech::kVisemeCount>* visemes(int seat) const override;
  void pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) override;
  void send_own(const show::TrackingSample& world_sample, double avatar_scale) override;
  std::string take_news() override;
  std::optional<std::pair<show::HeadMode, double>> head_mode(int seat) const override;
  std::string report() const override;

  // The performer's mic as the seat's, for the studio (the show file's source = "participant"):
  // measured here, its frames sent with the tracking.
  void set_own_mic(std::unique_ptr<OwnMic> mic) { own_mic_ = std::move(mic); }
  // The files this participant draws (show_model_infos), to say at joining where they differ from
  // the studio's.
  void set_own_models(std::vector<net::ModelInfo> models) { own_models_ = std::move(models); }
  const OwnMic* own_mic() const { return own_mic_.get(); }

  // Virtual clock: connects and joins before the show starts; false (and news saying why) when
  // the studio refused or did not answer within timeout_s.
  bool join_before_start(double timeout_s);

  bool joined() const { return session_.state() == net::ParticipantSession::State::joined; }
  int seat() const { return session_.seat(); }
  // True once a refusal says joining cannot work (wrong secret, show full…).
  bool refused() const { return session_.state() == net::ParticipantSession::State::refused; }

 private:
  struct Remote {
    net::JitterBuffer<net::SeatState> buffer;
    RemoteSeat seat;
    std::optional<uint32_t> last_ticks;  // the newest state taken into the buffer
    uint64_t received = 0;
  };
  void connect();
  void pump(uint32_t wait_ms = 0);
  void pump_events(uint32_t wait_ms, std::vector<net::Outgoing>& out);  // what has come, handled
  void pump_rest(std::vector<net::Outgoing>& out);  // reconnecting, pinging, what to say
  // Virtual clock: whether every other seat's newest state is at least at ticks.
  bool answered(uint32_t ticks) const;
  void flush(std::vector<net::Outgoing>& out);
  int64_t studio_now_us() const { return session_.clock().studio_from_local_us(now_us_()); }

  StudioLink link_;
  const std::vector<avatar::AvatarModel>& avatars_;
  uint64_t show_configs_applied_ = 0;  // the studio's ShowConfigs taken into the remote seats
  std::vector<glm::mat4> seats_;
  std::function<int64_t()> now_us_;
  std::unique_ptr<net::Transport> transport_;
  net::ParticipantSession session_;
  std::vector<Remote> remotes_;
  bool connected_ = false;
  int64_t last_ping_us_ = 0, retry_at_us_ = 0;
  int64_t last_clock_report_us_ = std::numeric_limits<int64_t>::min() / 2;  // the first as soon as it is ready
  net::ParticipantSession::State reported_ = net::ParticipantSession::State::starting;
  std::string news_;
  double show_time_s_ = 0.0;
  std::optional<uint32_t> sent_ticks_;  // the newest tracking sent (virtual clock: the frame's time)
  uint64_t tracking_sent_ = 0, lockstep_timeouts_ = 0, pongs_ = 0;
  // Of the transports before this one (each connection has its own).
  uint64_t earlier_packets_sent_ = 0, earlier_dropped_ = 0, earlier_duplicated_ = 0;
  double lockstep_wait_s_ = 0.0;
  // The largest turn of another seat's tracked head from one frame to the next, over the run.
  std::vector<std::optional<glm::dquat>> last_heads_;
  double largest_head_step_deg_ = 0.0;
  std::unique_ptr<OwnMic> own_mic_;
  std::vector<net::ModelInfo> own_models_;
  bool models_said_ = false;  // the comparison with the studio's files, said once
};

}  // namespace mesen::app
