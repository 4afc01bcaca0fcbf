// Pins the controller's geometry and switches: V_x/V_y from the seats (GAZE_MODEL.md §1 step 1),
// the exact split in preset `paper`, repeatability, and the opt-in extras of §4 staying opt-in.
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/head_eye_split.hpp"
#include "mesen/gaze/preset.hpp"
#include "scene.hpp"

namespace mesen::gaze {
namespace {

using namespace mesen::gaze::testing;
using S = SpeechState;
constexpr double kDt = 1.0 / 90.0;

// Cycles self through listening, speaking and idle every 2.5 s (the partner in the matching role).
void cycle_states(int k, Scene& s) {
  switch ((k / 225) % 4) {
    case 0: set_states(s, {S::Listening, S::SpeakingLong}); break;
    case 1: set_states(s, {S::SpeechStart, S::Listening}); break;
    case 2: set_states(s, {S::Idle, S::Idle}); break;
    default: set_states(s, {S::SpeakingShort, S::Listening}); break;
  }
}

// A seat placed off-axis and a torso turned 25° and leaning back 10°, so that every frame
// conversion of §1 step 1 matters.
Scene skewed_scene() {
  Scene s = two_facing();
  s.world_from_torso.position_m = {0.3, 1.0, -0.2};
  s.world_from_torso.orientation = glm::angleAxis(rad(25.0), glm::dvec3{0.0, 1.0, 0.0}) *
                                   glm::angleAxis(rad(-10.0), glm::dvec3{1.0, 0.0, 0.0});
  s.seats[1].face_world_m = {1.2, 1.75, 2.1};
  s.seats[1].chest_world_m = {1.2, 1.40, 2.1};
  return s;
}

// V_x, V_y of a world point, computed with rotation matrices written out here: torso = Mᵀ (world
// − position) with M = R_y(25°) R_x(−10°), then relative to the eyes.
Angles2 expected_direction(const Scene& s, const glm::dvec3& world_m) {
  const double cy = std::cos(rad(25.0)), sy = std::sin(rad(25.0));
  const double cx = std::cos(rad(-10.0)), sx = std::sin(rad(-10.0));
  // M = R_y R_x, rows.
  const double m[3][3] = {{cy, sy * sx, sy * cx}, {0.0, cx, -sx}, {-sy, cy * sx, cy * cx}};
  const glm::dvec3 d = world_m - s.world_from_torso.position_m;
  double t[3];
  for (int c = 0; c < 3; ++c) t[c] = m[0][c] * d.x + m[1][c] * d.y + m[2][c] * d.z;  // Mᵀ d
  const double x = t[0] - s.torso_eyes_m.x, y = t[1] - s.torso_eyes_m.y, z = t[2] - s.torso_eyes_m.z;
  return {deg(std::atan2(x, z)), deg(std::atan2(y, std::hypot(x, z)))};
}

void expect_same(const GazeOutput& a, const GazeOutput& b, int frame) {
  ASSERT_EQ(a.head_yaw_deg, b.head_yaw_deg) << frame;
  ASSERT_EQ(a.head_pitch_deg, b.head_pitch_deg) << frame;
  ASSERT_EQ(a.left_eye.yaw_deg, b.left_eye.yaw_deg) << frame;
  ASSERT_EQ(a.left_eye.pitch_deg, b.left_eye.pitch_deg) << frame;
  ASSERT_EQ(a.right_eye.yaw_deg, b.right_eye.yaw_deg) << frame;
  ASSERT_EQ(a.right_eye.pitch_deg, b.right_eye.pitch_deg) << frame;
  ASSERT_EQ(a.eyelid_closure, b.eyelid_closure) << frame;
  ASSERT_EQ(a.target, b.target) << frame;
  ASSERT_EQ(a.shift_started, b.shift_started) << frame;
  ASSERT_EQ(a.blink_started, b.blink_started) << frame;
}

TEST(GazeController, SameSeedGivesIdenticalOutputs) {
  for (const GazePreset& preset : {preset_paper(), preset_natural()}) {
    GazeController a(preset, Personality{0.8, 0.9, 0.1, 0.1}, 42);
    GazeController b(preset, Personality{0.8, 0.9, 0.1, 0.1}, 42);
    Scene sa = skewed_scene(), sb = skewed_scene();
    const std::vector<Frame> fa = record(a, sa, 5400, kDt, cycle_states);
    const std::vector<Frame> fb = record(b, sb, 5400, kDt, cycle_states);
    for (std::size_t k = 0; k < fa.size(); ++k) expect_same(fa[k].out, fb[k].out, static_cast<int>(k));
  }
}

TEST(GazeController, DifferentSeedsGiveDifferentTargets) {
  GazeController a(preset_paper(), Personality{}, 1);
  GazeController b(preset_paper(), Personality{}, 2);
  Scene sa = two_facing(), sb = two_facing();
  const std::vector<Frame> fa = record(a, sa, 2700, kDt, cycle_states);
  const std::vector<Frame> fb = record(b, sb, 2700, kDt, cycle_states);
  int differ = 0;
  for (std::size_t k = 0; k < fa.size(); ++k) differ += fa[k].out.target == fb[k].out.target ? 0 : 1;
  EXPECT_GT(differ, 270);
}

TEST(GazeController, PaperSplitsEveryFrameExactlyAsTheTable) {
  // σ = 0: the head and eye angles are split_gaze(V_x, V_y, α, β) of the current target.
  for (const Personality& who : {Personality{1.0, 1.0}, Personality{0.6, 0.8}, Personality{0.3, 0.5}}) {
    GazeController c(preset_paper(), who, 7);
    Scene s = skewed_scene();
    const std::vector<Frame> frames = record(c, s, 5400, kDt, cycle_states);
    int shifts = 0;
    for (const Frame& f : frames) {
      const GazeOutput& o = f.out;
      const HeadEyeSplit e = split_gaze(o.target_yaw_deg, o.target_pitch_deg, who.alpha, who.beta);
      ASSERT_NEAR(o.head_yaw_deg, e.head_yaw_deg, 1e-9) << f.t_s;
      ASSERT_NEAR(o.head_pitch_deg, e.head_pitch_deg, 1e-9) << f.t_s;
      ASSERT_NEAR(o.left_eye.yaw_deg, e.eye_yaw_deg, 1e-9) << f.t_s;
      ASSERT_NEAR(o.left_eye.pitch_deg, e.eye_pitch_deg, 1e-9) << f.t_s;
      shifts += o.shift_started ? 1 : 0;
    }
    EXPECT_GT(shifts, 40);  // the check covered many targets
  }
}

TEST(GazeController, APersonalityEditedLiveTakesEffectFromTheNextShift) {
  // The operator's console changes α and β mid-show: the shift under way keeps the old split,
  // every shift after it has the new one.
  const Personality before{1.0, 1.0}, edited{0.3, 0.5};
  GazeController c(preset_paper(), before, 7);
  Scene s = skewed_scene();
  record(c, s, 2700, kDt, cycle_states);
  c.set_personality(edited);
  EXPECT_EQ(c.personality().alpha, 0.3);
  const std::vector<Frame> after = record(c, s, 2700, kDt, cycle_states);
  bool shifted = false;
  int old_frames = 0, new_frames = 0;
  for (const Frame& f : after) {
    shifted = shifted || f.out.shift_started;
    const Personality& who = shifted ? edited : before;
    const HeadEyeSplit e = split_gaze(f.out.target_yaw_deg, f.out.target_pitch_deg, who.alpha, who.beta);
    ASSERT_NEAR(f.out.head_yaw_deg, e.head_yaw_deg, 1e-9) << f.t_s;
    ASSERT_NEAR(f.out.left_eye.yaw_deg, e.eye_yaw_deg, 1e-9) << f.t_s;
    ++(shifted ? new_frames : old_frames);
  }
  EXPECT_GT(new_frames, 1000);
}

TEST(GazeController, FaceAndUpperBodyDirectionsFollowTheGeometry) {
  GazeController c(preset_paper(), Personality{}, 8);
  Scene s = skewed_scene();
  const Angles2 face = expected_direction(s, s.seats[1].face_world_m);
  const Angles2 chest = expected_direction(s, s.seats[1].chest_world_m);
  int faces = 0, chests = 0;
  for (const Frame& f : record(c, s, 5400, kDt, cycle_states)) {
    const GazeOutput& o = f.out;
    ASSERT_EQ(o.target.seat, 1);
    if (o.target.kind == TargetKind::Face) {
      ++faces;
      ASSERT_NEAR(o.target_yaw_deg, face.yaw_deg, 1e-9);
      ASSERT_NEAR(o.target_pitch_deg, face.pitch_deg, 1e-9);
    } else if (o.target.kind == TargetKind::UpperBody) {
      ++chests;
      ASSERT_NEAR(o.target_yaw_deg, chest.yaw_deg, 1e-9);
      ASSERT_NEAR(o.target_pitch_deg, chest.pitch_deg, 1e-9);
    }
  }
  EXPECT_GT(faces, 0);
  EXPECT_GT(chests, 0);
}

TEST(GazeController, AvertedPointsAreTenToTwentyFiveDegreesOffThePartnersFace) {
  GazeController c(preset_paper(), Personality{}, 9);
  Scene s = skewed_scene();
  const Angles2 face = expected_direction(s, s.seats[1].face_world_m);
  int averted = 0;
  for (const Frame& f : record(c, s, 5400, kDt, cycle_states)) {
    if (f.out.target.kind != TargetKind::Averted) continue;
    ++averted;
    const double off = std::hypot(f.out.target_yaw_deg - face.yaw_deg, f.out.target_pitch_deg - face.pitch_deg);
    ASSERT_GE(off, 10.0 - 1e-9);
    ASSERT_LE(off, 25.0 + 1e-9);
  }
  EXPECT_GT(averted, 0);
}

TEST(GazeController, PaperHasNoBlinksNoVergenceAndNoCamera) {
  Personality host;
  host.is_host = true;
  GazeController c(preset_paper(), host, 10);
  Scene s = skewed_scene();
  s.camera_world_m = glm::dvec3{1.0, 2.0, 3.0};
  for (const Frame& f : record(c, s, 5400, kDt, cycle_states)) {
    ASSERT_FALSE(f.out.blink_started);
    ASSERT_EQ(f.out.eyelid_closure, 0.0);
    ASSERT_EQ(f.out.left_eye.yaw_deg, f.out.right_eye.yaw_deg);
    ASSERT_EQ(f.out.left_eye.pitch_deg, f.out.right_eye.pitch_deg);
    ASSERT_NE(f.out.target.kind, TargetKind::Camera);
  }
}

TEST(GazeController, VergenceAimsEachEyeAtThePoint) {
  // Partner straight ahead 2 m away; with α = β = 1 neither face (0°) nor chest (−7.1°) moves
  // the head, so each eye's angle is simply the direction from that eye to the point.
  GazePreset preset = preset_paper();
  preset.vergence = true;
  GazeController c(preset, Personality{}, 11);
  Scene s = two_facing(2.0, 0.25);
  const double h = preset.interpupillary_m / 2.0;  // the left eye is at +X
  int checked = 0;
  for (const Frame& f : record(c, s, 2700, kDt, cycle_states)) {
    const GazeOutput& o = f.out;
    double y = 0.0;
    if (o.target.kind == TargetKind::Face) y = 0.0;
    else if (o.target.kind == TargetKind::UpperBody) y = -0.25;
    else continue;
    ASSERT_NEAR(o.head_yaw_deg, 0.0, 1e-9);
    ASSERT_NEAR(o.head_pitch_deg, 0.0, 1e-9);
    ASSERT_NEAR(o.left_eye.yaw_deg, deg(std::atan2(-h, 2.0)), 1e-9);
    ASSERT_NEAR(o.right_eye.yaw_deg, deg(std::atan2(h, 2.0)), 1e-9);
    ASSERT_NEAR(o.left_eye.pitch_deg, deg(std::atan2(y, std::hypot(h, 2.0))), 1e-9);
    ASSERT_NEAR(o.right_eye.pitch_deg, deg(std::atan2(y, std::hypot(h, 2.0))), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(GazeController, MeasuredEyesReplaceTheModelsEyes) {
  Scene s = skewed_scene();
  s.measured_eyes = EyeAngles{12.0, -3.0};
  GazeController natural(preset_natural(), Personality{}, 12);
  for (const Frame& f : record(natural, s, 2700, kDt, cycle_states)) {
    ASSERT_EQ(f.out.left_eye.yaw_deg, 12.0);
    ASSERT_EQ(f.out.left_eye.pitch_deg, -3.0);
    ASSERT_EQ(f.out.right_eye.yaw_deg, 12.0);
    ASSERT_EQ(f.out.right_eye.pitch_deg, -3.0);
  }
  // Preset paper has the switch off: the measurement is ignored.
  GazeController paper(preset_paper(), Personality{}, 12);
  for (const Frame& f : record(paper, s, 2700, kDt, cycle_states)) {
    const HeadEyeSplit e = split_gaze(f.out.target_yaw_deg, f.out.target_pitch_deg, 1.0, 1.0);
    ASSERT_NEAR(f.out.left_eye.yaw_deg, e.eye_yaw_deg, 1e-9);
    ASSERT_NEAR(f.out.left_eye.pitch_deg, e.eye_pitch_deg, 1e-9);
  }
}

TEST(GazeController, CameraLooksOnlyForAHostAndAimAtTheCamera) {
  Scene s = skewed_scene();
  s.camera_world_m = glm::dvec3{1.5, 2.2, 3.5};
  const Angles2 camera = expected_direction(s, *s.camera_world_m);
  auto camera_frames = [&](bool host, bool camera_present) {
    Personality who;
    who.is_host = host;
    Scene scene = s;
    if (!camera_present) scene.camera_world_m.reset();
    GazeController c(preset_natural(), who, 13);
    int n = 0;
    for (const Frame& f : record(c, scene, 54000, kDt, cycle_states)) {
      if (f.out.target.kind != TargetKind::Camera) continue;
      ++n;
      EXPECT_NEAR(f.out.target_yaw_deg, camera.yaw_deg, 1e-9);
      EXPECT_NEAR(f.out.target_pitch_deg, camera.pitch_deg, 1e-9);
    }
    return n;
  };
  EXPECT_GT(camera_frames(true, true), 0);
  EXPECT_EQ(camera_frames(false, true), 0);
  EXPECT_EQ(camera_frames(true, false), 0);
}

TEST(GazeController, AListenerAmongThreeLooksAtTheSpeaker) {
  GazeController c(preset_paper(), Personality{}, 14);
  Scene s = three_around();
  set_states(s, {S::Listening, S::Listening, S::SpeakingLong});
  int looks = 0;
  for (const Frame& f : record(c, s, 5400, kDt)) {
    ASSERT_EQ(f.out.target.seat, 2);  // looks and averted points alike are about the speaker
    looks += f.out.target.at_partner() ? 1 : 0;
  }
  EXPECT_GT(looks, 0);
}

TEST(GazeController, ASpeakerAmongThreeTurnsFromListenerToListener) {
  GazeController c(preset_paper(), Personality{}, 15);
  Scene s = three_around();
  set_states(s, {S::SpeakingLong, S::Listening, S::Listening});
  int looks = 0, switches = 0, previous = -1;
  bool was_looking = false;
  for (const Frame& f : record(c, s, 54000, kDt)) {
    const bool looking = f.out.target.at_partner();
    if (looking && !was_looking) {
      ASSERT_TRUE(f.out.target.seat == 1 || f.out.target.seat == 2);
      if (previous >= 0) {
        ++looks;
        switches += f.out.target.seat != previous ? 1 : 0;
      }
      previous = f.out.target.seat;
    }
    was_looking = looking;
  }
  ASSERT_GT(looks, 300);
  // The listener looked at least recently is favoured (GAZE_MODEL.md §3).
  EXPECT_GT(static_cast<double>(switches) / looks, 0.5);
}

TEST(GazeController, ALookDrawnWhileLookingKeepsItsTarget) {
  // §2: on a change of state the episode is re-decided; a "look" drawn while already looking
  // keeps the target (no new shift), so the face/upper-body choice survives the state change.
  GazeController c(preset_paper(), Personality{}, 18);
  Scene s = two_facing();
  auto alternate = [](int k, Scene& scene) {
    if ((k / 45) % 2 == 0) set_states(scene, {S::Listening, S::SpeakingLong});
    else set_states(scene, {S::SpeakingShort, S::Listening});
  };
  const std::vector<Frame> frames = record(c, s, 90 * 600, kDt, alternate);
  int kept = 0;
  for (std::size_t k = 45; k < frames.size(); k += 45) {  // the frames where the state changed
    const GazeOutput& before = frames[k - 1].out;
    const GazeOutput& after = frames[k].out;
    if (!before.target.at_partner() || !after.target.at_partner()) continue;
    ASSERT_EQ(after.target, before.target) << frames[k].t_s;
    ASSERT_FALSE(after.shift_started) << frames[k].t_s;
    ++kept;
  }
  EXPECT_GT(kept, 100);
}

TEST(GazeController, PersonalityIsDrawnAgainAtEveryShift) {
  // §1 step 5: α' ~ N(α, σ_α), β' ~ N(β, σ_β) per shift. The partner's face sits at 10° yaw and
  // 5° pitch, inside the eyes-only zone, so eye = α' V and head = β' (1 − α') V show α', β'.
  Scene s = two_facing();
  const glm::dvec3 eyes{0.0, 1.6, 0.05};
  s.seats[1].face_world_m =
      eyes + 2.0 * glm::dvec3{std::cos(rad(5.0)) * std::sin(rad(10.0)), std::sin(rad(5.0)),
                              std::cos(rad(5.0)) * std::cos(rad(10.0))};
  GazeController c(preset_paper(), Personality{0.5, 0.7, 0.1, 0.1}, 16);
  set_states(s, {S::Listening, S::SpeakingLong});
  std::vector<double> alphas, betas;
  bool in_face_shift = false;
  double alpha = 0.0, beta = 0.0;
  for (const Frame& f : record(c, s, 90 * 1200, kDt)) {
    const GazeOutput& o = f.out;
    if (o.target.kind != TargetKind::Face) {
      in_face_shift = false;
      continue;
    }
    ASSERT_NEAR(o.target_yaw_deg, 10.0, 1e-9);
    ASSERT_NEAR(o.target_pitch_deg, 5.0, 1e-9);
    const double a = o.left_eye.yaw_deg / 10.0;
    const double b = o.head_yaw_deg / (10.0 * (1.0 - a));
    ASSERT_NEAR(o.left_eye.pitch_deg, a * 5.0, 1e-9);  // one α' for both axes
    if (in_face_shift && !o.shift_started) {
      ASSERT_NEAR(a, alpha, 1e-12) << f.t_s;  // constant within a shift
      ASSERT_NEAR(b, beta, 1e-12) << f.t_s;
      continue;
    }
    in_face_shift = true;
    alpha = a;
    beta = b;
    ASSERT_GE(a, 0.0);
    ASSERT_LE(a, 1.0);
    alphas.push_back(a);
    betas.push_back(b);
  }
  auto mean_sd = [](const std::vector<double>& v) {
    double m = 0.0, m2 = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) m2 += (x - m) * (x - m);
    return std::pair{m, std::sqrt(m2 / static_cast<double>(v.size() - 1))};
  };
  ASSERT_GT(alphas.size(), 300u);
  const auto [am, asd] = mean_sd(alphas);
  const auto [bm, bsd] = mean_sd(betas);
  EXPECT_NEAR(am, 0.5, 0.02);
  EXPECT_NEAR(asd, 0.1, 0.015);
  EXPECT_NEAR(bm, 0.7, 0.02);
  EXPECT_NEAR(bsd, 0.1, 0.015);
}

TEST(GazeController, ALoneSeatLooksAroundButNeverAtAPartner) {
  for (const GazePreset& preset : {preset_paper(), preset_natural()}) {
    GazeController c(preset, Personality{}, 17);
    Scene s = two_facing();
    s.seats.resize(1);
    for (const Frame& f : record(c, s, 2700, kDt)) {
      ASSERT_FALSE(f.out.target.at_partner());
      ASSERT_TRUE(std::isfinite(f.out.head_yaw_deg) && std::isfinite(f.out.left_eye.yaw_deg));
      ASSERT_TRUE(std::isfinite(f.out.target_yaw_deg) && std::isfinite(f.out.target_pitch_deg));
    }
  }
}

}  // namespace
}  // namespace mesen::gaze
