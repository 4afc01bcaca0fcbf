// mesen demo end to end (label e2e): the studio and two participant processes on the simulated
// runtime, on the virtual clock, the bundled conversation (and a show of three seats). What the show did is read back from
// what it wrote: the states CSV against the conversation's labels, the eyes' frames for the other
// avatar, the summary against the states, and a second run for the same bytes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "mesen/broadcast/cut_list.hpp"
#include "mesen/render/png_file.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/rttm.hpp"
#include "mp4_probe.hpp"
#include "participant_run.hpp"

namespace mesen::app::test {
namespace {

struct Tick {
  double t_s = 0.0;
  std::string state, target;
  bool speaking = false;
};

// states.csv: t_s,seat,state,speaking,target,head_yaw_deg,eye_yaw_deg → per seat, in time order.
std::vector<std::vector<Tick>> read_states(const std::filesystem::path& path, int seat_count = 2) {
  std::vector<std::vector<Tick>> seats(static_cast<size_t>(seat_count));
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,seat,state,speaking,target,head_yaw_deg,eye_yaw_deg");
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string t, seat, state, speaking, target;
    std::getline(fields, t, ',');
    std::getline(fields, seat, ',');
    std::getline(fields, state, ',');
    std::getline(fields, speaking, ',');
    std::getline(fields, target, ',');
    if (seat.size() != 1 || seat[0] < 'a' || seat[0] >= 'a' + seat_count) {
      ADD_FAILURE() << "a row for seat '" << seat << "': " << line;
      continue;
    }
    seats[size_t(seat[0] - 'a')].push_back({std::stod(t), state, target, speaking == "1"});
  }
  return seats;
}

bool labelled(const std::vector<speech::Interval>& intervals, double t_s) {
  for (const speech::Interval& i : intervals)
    if (t_s >= i.start_s && t_s < i.end_s) return true;
  return false;
}

// The share of a seat's ticks whose speaking flag is what the bundled conversation's labels say
// of its channel `channel`.
double share_as_labelled(const std::vector<Tick>& ticks, int channel) {
  static const speech::VoiceActivity labels = speech::read_rttm(std::string(MESEN_ASSET_DIR) + "/conversation/two_mics.rttm");
  int agree = 0;
  for (const Tick& t : ticks) agree += t.speaking == labelled(labels.per_seat[size_t(channel)], t.t_s) ? 1 : 0;
  return ticks.empty() ? 0.0 : double(agree) / double(ticks.size());
}

bool speaking_state(const std::string& state) { return state == "speech-start" || state.rfind("speaking", 0) == 0; }

// Share of a view's pixels, per eye (left half, right half), of one avatar's clothes: the guest's
// yellow hoodie, the host's navy suit (the sky and the guest's jeans are other blues).
std::array<double, 2> share_per_eye(const render::RgbaImage& image, bool (*is_it)(const uint8_t*)) {
  std::array<double, 2> share{};
  const uint32_t half = image.width_px / 2;
  for (uint32_t y = 0; y < image.height_px; ++y)
    for (uint32_t x = 0; x < 2 * half; ++x) share[x / half] += is_it(image.pixel(x, y)) ? 1.0 : 0.0;
  for (double& s : share) s /= double(half) * image.height_px;
  return share;
}
bool guest_hoodie(const uint8_t* p) { return p[0] > 180 && p[1] > 100 && p[1] < 200 && p[2] < 90 && p[0] - p[1] > 30; }
bool host_suit(const uint8_t* p) { return p[0] < 64 && p[1] >= 32 && p[1] < 72 && p[2] >= 80 && p[2] < 130; }
// The panelist's forest-green jacket (nothing else in the set is green).
bool panelist_jacket(const uint8_t* p) { return p[1] > p[0] + 25 && p[1] > p[2] + 10 && p[1] >= 45 && p[0] < 100; }

// The summary's line for seat k says it looked at `whom` ("its partner", "a partner") as often as
// the states file has it, within the model's figure for that much time.
void expect_summary_share(const std::string& output, const std::vector<Tick>& ticks, int k, const std::string& whom) {
  int at_partner = 0;
  for (const Tick& t : ticks) at_partner += t.target == "face" || t.target == "upper_body" ? 1 : 0;
  const double share_pct = 100.0 * at_partner / double(ticks.size());
  std::smatch m;
  const std::regex line(std::string("seat ") + char('a' + k) + "[^\\n]*looked at " + whom +
                        " ([0-9]+)% of the time \\(the model: ([0-9]+)% ± ([0-9]+)%");
  ASSERT_TRUE(std::regex_search(output, m, line)) << output;
  EXPECT_NEAR(std::stod(m[1]), share_pct, 1.0) << "seat " << char('a' + k);
  EXPECT_LE(std::abs(std::stod(m[1]) - std::stod(m[2])), std::stod(m[3])) << "seat " << char('a' + k);
}

std::vector<std::filesystem::path> frames_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> frames;
  for (const auto& e : std::filesystem::directory_iterator(dir)) frames.push_back(e.path());
  std::sort(frames.begin(), frames.end());
  return frames;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DemoEndToEnd, TwentySecondsOfShow) {
  const std::filesystem::path out = fresh_dir("demo20");
  const ParticipantRun run = run_mesen({"demo", "--seconds", "20", "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, testing::HasSubstr("demo: done"));

  // Every process drew and wrote: 20 s of show at 30 Hz, a frame of each view a second.
  EXPECT_EQ(frames_in(out / "program").size(), 20u);
  for (const char* seat : {"seat_a", "seat_b"}) EXPECT_EQ(frames_in(out / seat).size(), 20u) << seat;
  EXPECT_THAT(run.output, testing::ContainsRegex("seat a frames: 599 drawn of 600, 0 missed"));
  EXPECT_THAT(run.output, testing::ContainsRegex("seat b frames: 599 drawn of 600, 0 missed"));
  EXPECT_THAT(run.output, testing::ContainsRegex("tracking up [0-9]+ sent, 0 not received"));

  // Each seat's speech follows the conversation's labels: the live detector's speaking flag
  // (with its 250 ms hangover) agrees on most ticks, and where one seat holds the floor the
  // states say who speaks and who listens.
  const speech::VoiceActivity labels = speech::read_rttm(std::string(MESEN_ASSET_DIR) + "/conversation/two_mics.rttm");
  ASSERT_EQ(labels.seats(), 2);
  const auto ticks = read_states(out / "states.csv");
  for (int k = 0; k < 2; ++k) {
    ASSERT_GT(ticks[size_t(k)].size(), 590u);
    int agree = 0, floor_ticks = 0, floor_right = 0;
    for (size_t i = 0; i < ticks[size_t(k)].size(); ++i) {
      const Tick& me = ticks[size_t(k)][i];
      const Tick& other = ticks[size_t(1 - k)][std::min(i, ticks[size_t(1 - k)].size() - 1)];
      agree += me.speaking == labelled(labels.per_seat[size_t(k)], me.t_s) ? 1 : 0;
      // Held floor: this seat labelled for the last 0.5 s, the other not since 0.5 s.
      bool holds = true;
      for (double back = 0.0; back <= 0.5 && holds; back += 0.05)
        holds = labelled(labels.per_seat[size_t(k)], me.t_s - back) && !labelled(labels.per_seat[size_t(1 - k)], me.t_s - back);
      if (!holds) continue;
      ++floor_ticks;
      // The other listens, or is still yielding the turn it just ended (GAZE_MODEL.md §4).
      floor_right += speaking_state(me.state) && (other.state == "listening" || other.state == "yielding") ? 1 : 0;
    }
    const double agreement = double(agree) / double(ticks[size_t(k)].size());
    std::printf("seat %c: speaking flag agrees with the labels on %.1f%% of %zu ticks; holding the floor, states right on "
                "%d of %d ticks\n", 'a' + k, 100.0 * agreement, ticks[size_t(k)].size(), floor_right, floor_ticks);
    EXPECT_GE(agreement, 0.90) << "seat " << char('a' + k);
    ASSERT_GT(floor_ticks, 60) << "the conversation gives seat " << char('a' + k) << " the floor in its first 20 s";
    EXPECT_GE(double(floor_right) / floor_ticks, 0.90) << "seat " << char('a' + k);
  }

  // The summary's gaze share is the states file's, and within the model's for that much time.
  for (int k = 0; k < 2; ++k) expect_summary_share(run.output, ticks[size_t(k)], k, "its partner");

  // Each performer sees the other avatar: seat a the guest's hoodie, seat b the host's suit, in
  // both eyes, in most frames (seat b's scenario looks down and away at times).
  const auto frames_showing = [&](const char* seat, bool (*is_it)(const uint8_t*)) {
    int showing = 0;
    for (const auto& frame : frames_in(out / seat)) {
      const std::array<double, 2> share = share_per_eye(render::read_png(frame.string()), is_it);
      showing += share[0] > 0.005 && share[1] > 0.005 ? 1 : 0;
    }
    return showing;
  };
  const int a_sees_guest = frames_showing("seat_a", guest_hoodie), b_sees_host = frames_showing("seat_b", host_suit);
  std::printf("the other avatar in both eyes: seat a in %d of 20 frames, seat b in %d of 20\n", a_sees_guest, b_sees_host);
  EXPECT_GE(a_sees_guest, 15);
  EXPECT_GE(b_sees_host, 12);
  // ... and the program shows each of them, in its close-ups and group shots.
  int program_guest = 0, program_host = 0;
  for (const auto& frame : frames_in(out / "program")) {
    const render::RgbaImage program = render::read_png(frame.string());
    const std::array<double, 2> guest = share_per_eye(program, guest_hoodie), host = share_per_eye(program, host_suit);
    program_guest += guest[0] + guest[1] > 0.01 ? 1 : 0;
    program_host += host[0] + host[1] > 0.01 ? 1 : 0;
  }
  std::printf("the program shows the guest in %d of 20 frames, the host in %d\n", program_guest, program_host);
  EXPECT_GE(program_guest, 4);
  EXPECT_GE(program_host, 4);

  // The recording: the whole show at 30 fps with its sound, cut where the cut list says.
  const broadcast::testing::Probed video = broadcast::testing::probe_mp4((out / "show.mp4").string());
  EXPECT_EQ(video.video_codec, "h264");
  EXPECT_EQ(video.audio_codec, "aac");
  EXPECT_EQ(video.width_px, 640);
  EXPECT_EQ(video.height_px, 360);
  EXPECT_NEAR(video.fps, 30.0, 1e-6);
  EXPECT_EQ(video.frames.size(), 600u);
  EXPECT_NEAR(video.audio_duration_s(), 20.0, 1.0 / 30.0);
  EXPECT_THAT(run.output, testing::HasSubstr("recorded " + (out / "show.mp4").string() + ": 600 frames at 30 fps (20.0 s)"));

  const std::string csv = bytes_of(out / "cuts.csv");
  const std::vector<broadcast::Cut> cuts = broadcast::parse_cuts_edl(bytes_of(out / "cuts.edl"), 30, 2);
  ASSERT_GE(cuts.size(), 3u) << csv;  // the start and two cuts at least
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t(cuts.size() + 1)) << csv;
  // The picture changes at each cut far more than from frame to frame within a shot.
  std::vector<double> within;
  std::vector<size_t> cut_frames;
  for (size_t i = 1; i < cuts.size(); ++i) cut_frames.push_back(size_t(std::llround(cuts[i].time_s * 30.0)));
  for (size_t n = 1; n < video.frames.size(); ++n)
    if (std::find(cut_frames.begin(), cut_frames.end(), n) == cut_frames.end())
      within.push_back(broadcast::testing::thumb_difference(video.frames[n - 1], video.frames[n]));
  std::sort(within.begin(), within.end());
  const double within_p95 = within[within.size() * 95 / 100];
  for (const size_t n : cut_frames) {
    ASSERT_LT(n, video.frames.size());
    const double at_cut = broadcast::testing::thumb_difference(video.frames[n - 1], video.frames[n]);
    std::printf("cut at frame %zu: the picture changes by %.1f (within shots: %.2f at the 95th percentile)\n", n, at_cut,
                within_p95);
    EXPECT_GT(at_cut, 4.0 * within_p95 + 2.0) << "frame " << n;
  }

  // The sound is the conversation's: where it is loud, somebody is labelled speaking (the mics'
  // mix against the labels, 100 ms windows, the recording's clock).
  int loud = 0, loud_and_labelled = 0;
  const size_t window = size_t(video.audio_rate_hz) / 10;
  for (size_t start = 0; start + window <= video.audio.size(); start += window) {
    double energy = 0.0;
    for (size_t i = start; i < start + window; ++i) energy += double(video.audio[i]) * video.audio[i];
    if (std::sqrt(energy / double(window)) < 0.02) continue;
    ++loud;
    const double t_s = video.audio_time_s(start + window / 2) - (video.frames[1].time_s - 1.0 / 30.0);
    loud_and_labelled += labelled(labels.per_seat[0], t_s) || labelled(labels.per_seat[1], t_s) ? 1 : 0;
  }
  std::printf("the recording's sound: %d loud windows of 100 ms, %d of them labelled speech\n", loud, loud_and_labelled);
  EXPECT_GT(loud, 50);
  EXPECT_GE(double(loud_and_labelled) / loud, 0.9);
}

TEST(DemoEndToEnd, TheSameShowGivesTheSameBytes) {
  std::array<std::filesystem::path, 2> outs = {fresh_dir("demo_once"), fresh_dir("demo_twice")};
  for (const auto& out : outs) {
    const ParticipantRun run = run_mesen({"demo", "--seconds", "2", "--frames-every", "0.5", "--out", out.string()}, {});
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  int compared = 0;
  for (const char* dir : {"program", "seat_a", "seat_b"}) {
    const auto first = frames_in(outs[0] / dir), second = frames_in(outs[1] / dir);
    ASSERT_EQ(first.size(), 4u) << dir;
    ASSERT_EQ(second.size(), first.size()) << dir;
    for (size_t i = 0; i < first.size(); ++i, ++compared)
      EXPECT_TRUE(bytes_of(first[i]) == bytes_of(second[i])) << first[i] << " and " << second[i] << " differ";
  }
  EXPECT_EQ(bytes_of(outs[0] / "states.csv"), bytes_of(outs[1] / "states.csv"));
  EXPECT_EQ(compared, 12);
}

// Three seats: the three-seat set, a third participant and a conversation made for three mics.
// Every seat's speaking flag follows that conversation's labels, every performer sees both others,
// and the summary's gaze shares are the states file's and the model's.
TEST(DemoEndToEnd, ThreeSeats) {
  const std::filesystem::path out = fresh_dir("demo_three");
  const ParticipantRun run = run_mesen({"demo", "--seats", "3", "--seconds", "8", "--no-record", "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, testing::HasSubstr("demo: made a 3-mic conversation for the show"));
  EXPECT_EQ(frames_in(out / "program").size(), 8u);
  for (const char* seat : {"seat_a", "seat_b", "seat_c"}) EXPECT_EQ(frames_in(out / seat).size(), 8u) << seat;
  for (const char seat : {'a', 'b', 'c'})
    EXPECT_THAT(run.output, testing::ContainsRegex(std::string("seat ") + seat + " frames: 239 drawn of 240, 0 missed"));

  const speech::VoiceActivity labels = speech::read_rttm((out / "conversation.rttm").string());
  ASSERT_EQ(labels.seats(), 3);
  const auto ticks = read_states(out / "states.csv", 3);
  for (int k = 0; k < 3; ++k) {
    ASSERT_GT(ticks[size_t(k)].size(), 230u);
    int agree = 0, labelled_ticks = 0;
    for (const Tick& t : ticks[size_t(k)]) {
      agree += t.speaking == labelled(labels.per_seat[size_t(k)], t.t_s) ? 1 : 0;
      labelled_ticks += labelled(labels.per_seat[size_t(k)], t.t_s) ? 1 : 0;
    }
    const double agreement = double(agree) / double(ticks[size_t(k)].size());
    std::printf("seat %c: speaks on %d ticks by the labels; the speaking flag agrees on %.1f%% of %zu ticks\n", 'a' + k,
                labelled_ticks, 100.0 * agreement, ticks[size_t(k)].size());
    EXPECT_GT(labelled_ticks, 15) << "the conversation lets seat " << char('a' + k) << " speak";
    EXPECT_GE(agreement, 0.85) << "seat " << char('a' + k);
    expect_summary_share(run.output, ticks[size_t(k)], k, "a partner");
  }

  // Each performer sees the two others (in either eye: a seat at the side may be in one eye only).
  const auto frames_showing = [&](const char* seat, bool (*is_it)(const uint8_t*)) {
    int showing = 0;
    for (const auto& frame : frames_in(out / seat)) {
      const std::array<double, 2> share = share_per_eye(render::read_png(frame.string()), is_it);
      showing += share[0] + share[1] > 0.005 ? 1 : 0;
    }
    return showing;
  };
  const struct {
    const char* seat;
    bool (*first)(const uint8_t*);
    bool (*second)(const uint8_t*);
  } views[] = {{"seat_a", guest_hoodie, panelist_jacket}, {"seat_b", host_suit, panelist_jacket},
               {"seat_c", host_suit, guest_hoodie}};
  for (const auto& v : views) {
    const int first = frames_showing(v.seat, v.first), second = frames_showing(v.seat, v.second);
    std::printf("%s sees one partner in %d of 8 frames, the other in %d\n", v.seat, first, second);
    EXPECT_GE(first, 6) << v.seat;
    EXPECT_GE(second, 6) << v.seat;
  }
  int program_panelist = 0;
  for (const auto& frame : frames_in(out / "program")) {
    const std::array<double, 2> share = share_per_eye(render::read_png(frame.string()), panelist_jacket);
    program_panelist += share[0] + share[1] > 0.01 ? 1 : 0;
  }
  EXPECT_GE(program_panelist, 2) << "the program shows the third seat";
}

// The show file's head mode for seat a reaches seat a's participant (and the others, who draw
// seat a with it); seat b keeps the headset's.
TEST(DemoEndToEnd, TheShowFilesHeadModeReachesTheParticipants) {
  const std::filesystem::path out = fresh_dir("demo_head_mode");
  const std::filesystem::path show = out / "show.toml";
  std::ofstream(show) << "[[seats]]\nhead = \"model\"\n[[seats]]\n";
  const ParticipantRun run =
      run_mesen({"demo", "--seconds", "2", "--no-record", "--show-file", show.string(), "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(bytes_of(out / "seat_a.log"), testing::HasSubstr("seat a's head: model (the show's)"));
  EXPECT_THAT(bytes_of(out / "seat_b.log"), testing::Not(testing::HasSubstr("seat b's head:")));
}

// Each seat's own mic from the show file: the bundled conversation's channels swapped, so seat a
// hears what the labels say seat 1 said, and seat b seat 0.
TEST(DemoEndToEnd, TheShowFilesOwnMicsAreHeard) {
  const std::filesystem::path out = fresh_dir("demo_own_mics");
  const std::string conversation = std::string(MESEN_ASSET_DIR) + "/conversation/two_mics.flac";
  std::ofstream(out / "show.toml") << "[[seats]]\naudio = { source = \"file\", file = \"" << conversation
                                   << "\", channel = 1 }\n[[seats]]\naudio = { source = \"file\", file = \"" << conversation
                                   << "\", channel = 0 }\n";
  const ParticipantRun run = run_mesen(
      {"demo", "--seconds", "4", "--no-record", "--show-file", (out / "show.toml").string(), "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto ticks = read_states(out / "states.csv");
  for (int k = 0; k < 2; ++k)
    EXPECT_GE(share_as_labelled(ticks[size_t(k)], 1 - k), 0.85) << "seat " << char('a' + k) << " hears the other channel";
}

// Seat a's mic is its participant's (measured there, sent with the tracking), seat b's the
// studio's channel of the conversation: the speech pipeline takes both in step, and each seat's
// speaking follows its own labels.
TEST(DemoEndToEnd, AParticipantsOwnMicIsTheSeats) {
  const std::filesystem::path out = fresh_dir("demo_participant_mic");
  std::ofstream(out / "show.toml") << "[[seats]]\naudio = { source = \"participant\" }\n[[seats]]\n";
  const ParticipantRun run = run_mesen(
      {"demo", "--seconds", "4", "--no-record", "--show-file", (out / "show.toml").string(), "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto ticks = read_states(out / "states.csv");
  for (int k = 0; k < 2; ++k) EXPECT_GE(share_as_labelled(ticks[size_t(k)], k), 0.85) << "seat " << char('a' + k);
  std::ifstream studio_log(out / "studio.log"), seat_log(out / "seat_a.log");
  const std::string studio((std::istreambuf_iterator<char>(studio_log)), {}), seat((std::istreambuf_iterator<char>(seat_log)), {});
  // 4 s is 400 frames; the last tick is at 3.97 s.
  EXPECT_THAT(studio, testing::ContainsRegex("seat a's mic \\(its participant's\\): 39[0-9] frames received, 0 late, 0 filled in"));
  EXPECT_THAT(studio, testing::Not(testing::HasSubstr("seat b's mic (its participant's)")));
  EXPECT_THAT(seat, testing::ContainsRegex("the mic: 39[0-9] frames sent, 0 skipped"));
  EXPECT_THAT(run.output, testing::ContainsRegex("summary:.*\n  seat a's mic \\(its participant's\\): 39[0-9] frames received"));
}

// The director dissolves instead of cutting ([director] dissolve_s): the EDL says so (CMX 3600's
// D events), and in the recording each change is gradual: half way through, the picture lies
// between the shots before and after it, and no frame of it jumps as a cut does.
TEST(DemoEndToEnd, TheDirectorsDissolvesBlendTheShots) {
  const std::filesystem::path out = fresh_dir("demo_dissolves");
  std::ofstream(out / "show.toml") << "[director]\ndissolve_s = 1.0\n";
  const ParticipantRun run =
      run_mesen({"demo", "--seconds", "8", "--frames-every", "100", "--show-file", (out / "show.toml").string(), "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<broadcast::Cut> cuts = broadcast::parse_cuts_edl(bytes_of(out / "cuts.edl"), 30, 2);
  ASSERT_GE(cuts.size(), 2u) << bytes_of(out / "cuts.csv");
  EXPECT_THAT(run.output, testing::ContainsRegex("the director cut [0-9]+ times \\([0-9]+ of them dissolves\\)"));
  const broadcast::testing::Probed video = broadcast::testing::probe_mp4((out / "show.mp4").string());
  const auto diff = [&](size_t a, size_t b) { return broadcast::testing::thumb_difference(video.frames[a], video.frames[b]); };
  int checked = 0;
  for (size_t i = 1; i < cuts.size(); ++i) {
    EXPECT_NEAR(cuts[i].dissolve_s, 1.0, 0.5 / 30.0) << "change " << i;
    const size_t start = size_t(std::llround(cuts[i].time_s * 30.0)), end = start + 30;
    if (end + 1 >= video.frames.size()) continue;
    const double whole = diff(start - 1, end + 1), from_before = diff(start - 1, start + 15), to_after = diff(start + 15, end + 1);
    double largest_step = 0.0;
    for (size_t n = start; n <= end; ++n) largest_step = std::max(largest_step, diff(n - 1, n));
    std::printf("dissolve at %.2f s: shots %.1f apart; half way %.1f from the one before and %.1f from the one after; "
                "largest step %.1f\n", cuts[i].time_s, whole, from_before, to_after, largest_step);
    EXPECT_GT(whole, 8.0) << "two different shots";
    EXPECT_GT(from_before, 0.2 * whole);
    EXPECT_LT(from_before, 0.8 * whole);
    EXPECT_GT(to_after, 0.2 * whole);
    EXPECT_LT(to_after, 0.8 * whole);
    EXPECT_LT(largest_step, 0.25 * whole) << "a dissolve, not a cut";
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

// A/V sync through the whole show: a click on seat a's mic 2 s before the end, and the sync
// flash (a white frame) at the same show time: in the recorded file the click is heard within
// one frame of the flash. The show lasts 5 s here; MESEN_AV_SYNC_SHOW_S=600 makes it the ten
// minutes the issue asks for (about 20 minutes on two cores; README, measured figures).
TEST(DemoEndToEnd, AClickOnAMicIsHeardWithinAFrameOfTheFlashAtItsTime) {
  const std::filesystem::path out = fresh_dir("demo_av_sync");
  const char* asked = std::getenv("MESEN_AV_SYNC_SHOW_S");
  const int show_s = asked ? std::max(5, std::atoi(asked)) : 5;
  const int click_at_s = show_s - 2;
  speech::AudioClip clip;
  clip.channels = 2;
  clip.sample_rate_hz = 48000;
  clip.samples.assign(size_t(show_s) * 48000 * 2, 0.0f);
  for (size_t i = 0; i < clip.frames(); ++i)  // a quiet room, so the detector has a floor
    for (int k = 0; k < 2; ++k) clip.at(i, k) = 1e-4f * float(int((i * 7919 + size_t(k) * 104729) % 201) - 100) / 100.0f;
  for (size_t i = size_t(click_at_s) * 48000; i < size_t(click_at_s) * 48000 + 480; ++i)
    clip.at(i, 0) = i % 2 == 0 ? 0.8f : -0.8f;  // 10 ms
  speech::write_audio_file((out / "click.wav").string(), clip, speech::AudioFormat::Wav16);
  std::ofstream(out / "show.toml") << "[audio]\nfile = \"click.wav\"\n";
  const ParticipantRun run =
      run_mesen({"demo", "--seconds", std::to_string(show_s), "--frames-every", "3600", "--sync-flash-at",
                 std::to_string(click_at_s), "--show-file", (out / "show.toml").string(), "--out", out.string()},
                {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const broadcast::testing::Probed video = broadcast::testing::probe_mp4((out / "show.mp4").string());
  std::optional<size_t> flash;
  for (size_t n = 0; n < video.frames.size() && !flash; ++n) {
    const std::vector<uint8_t>& rgb = video.frames[n].thumb_rgb;
    if (std::all_of(rgb.begin(), rgb.end(), [](uint8_t v) { return v > 240; })) flash = n;
  }
  ASSERT_TRUE(flash.has_value()) << "no white frame in the recording";
  EXPECT_EQ(*flash, size_t(click_at_s) * 30u) << "the flash is the frame of its show time at 30 fps";
  std::optional<size_t> click;
  for (size_t i = size_t(video.audio_rate_hz); i < video.audio.size() && !click; ++i)
    if (std::abs(video.audio[i]) > 0.2f) click = i;
  ASSERT_TRUE(click.has_value()) << "no click in the recording's sound";
  const double flash_s = video.frames[*flash].time_s, click_s = video.audio_time_s(*click);
  std::printf("%d s show: the flash at %.4f s of the file, the click at %.4f s: %+.1f ms apart\n", show_s, flash_s,
              click_s, (click_s - flash_s) * 1e3);
  EXPECT_LE(std::abs(click_s - flash_s), 1.0 / 30.0);
}

TEST(DemoCommand, MoreSeatsThanTheShowHasAreRefused) {
  const ParticipantRun run = run_mesen({"demo", "--seats", "4", "--out", fresh_dir("demo4").string()}, {});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, testing::HasSubstr("--seats 4: the demo seats 2 or 3"));
}

}  // namespace
}  // namespace mesen::app::test
