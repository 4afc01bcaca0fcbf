// The studio set's contents, in metres; the stage's centre at the origin, audience toward +z.
#include "studio.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>
#include <numbers>
#include <tuple>

#include "set_geometry.hpp"

namespace mesen::assets {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0F;

MaterialSpec plain(const char* name, glm::vec3 srgb, float roughness, float metallic = 0.0F, float emissive = 0.0F) {
  MaterialSpec m;
  m.name = name;
  m.color_srgb = srgb;
  m.roughness = roughness;
  m.metallic = metallic;
  m.emissive = emissive;
  return m;
}

enum M : int {
  floor_mat, stage_mat, stage_trim, rug, backdrop_low, backdrop_high, light_strip, screen, chair_body, chair_cushion, chair_leg,
  table_top, table_base, mug_a, mug_b, audience_seat, riser, truss, fixture, lens, count
};

Primitive& prim(Mesh& mesh, int material) {
  for (Primitive& p : mesh.primitives)
    if (p.material == material) return p;
  mesh.primitives.emplace_back();
  mesh.primitives.back().material = material;
  return mesh.primitives.back();
}

// An armchair in its seat's frame: the origin on the floor under the cushion's centre, facing +z.
Mesh armchair(const char* name) {
  Mesh m;
  m.name = name;
  const float w = 0.40F, d = 0.38F;  // half width, half depth
  const float base_top = kSeatHeightM - 0.10F;
  for (const float sx : {-1.0F, 1.0F})
    for (const float sz : {-1.0F, 1.0F}) add_box(prim(m, chair_leg), {sx * (w - 0.05F), 0.04F, sz * (d - 0.05F)}, {0.025F, 0.04F, 0.025F});
  add_box(prim(m, chair_body), {0.0F, 0.08F + 0.5F * (base_top - 0.08F), 0.0F}, {w, 0.5F * (base_top - 0.08F), d});
  add_box(prim(m, chair_cushion), {0.0F, base_top + 0.05F, 0.03F}, {w - 0.12F, 0.05F, d - 0.07F});
  add_box(prim(m, chair_body), {0.0F, base_top + 0.30F, -d + 0.08F}, {w, 0.30F, 0.08F});  // back
  add_box(prim(m, chair_cushion), {0.0F, base_top + 0.33F, -d + 0.19F}, {w - 0.14F, 0.22F, 0.04F});  // back cushion
  for (const float sx : {-1.0F, 1.0F}) add_box(prim(m, chair_body), {sx * (w - 0.06F), base_top + 0.14F, 0.0F}, {0.06F, 0.14F, d});
  return m;
}

// Where a seat stands and which way it faces (yaw about +y from +z).
struct SeatPlace {
  const char* name;
  float x_m, z_m, yaw_rad;
};

// Two seats: 1.4 m apart, each turned 35° from face-to-face toward the audience. Three: a and b
// 1.6 m apart and c 0.85 m behind their middle, each facing the middle of the other two, turned
// 20° toward the audience (c faces it).
std::vector<SeatPlace> seat_places(int seats) {
  if (seats == 2) {
    const float turn_rad = (90.0F - kSeatTurnTowardAudienceDeg) * kDeg;  // yaw from +z
    const float half = 0.5F * kSeatSpacingM;
    return {{"seat_a", -half, 0.0F, turn_rad}, {"seat_b", half, 0.0F, -turn_rad}};
  }
  const glm::vec2 a{-0.8F, 0.25F}, b{0.8F, 0.25F}, c{0.0F, -0.6F};
  auto facing = [](glm::vec2 from, glm::vec2 to) { return std::atan2(to.x - from.x, to.y - from.y); };
  const float turn_rad = kThreeSeatTurnTowardAudienceDeg * kDeg;
  return {{"seat_a", a.x, a.y, facing(a, 0.5F * (b + c)) - turn_rad},
          {"seat_b", b.x, b.y, facing(b, 0.5F * (a + c)) + turn_rad},
          {"seat_c", c.x, c.y, facing(c, 0.5F * (a + b))}};
}

}  // namespace

StudioSet make_studio(int seat_count) {
  if (seat_count != 2 && seat_count != 3) throw std::invalid_argument("make_studio: sets for 2 or 3 seats");
  StudioSet set;
  set.materials.resize(count);
  set.materials[floor_mat] = plain("studio_floor", {0.11F, 0.11F, 0.13F}, 0.6F);
  set.materials[stage_mat] = plain("stage_wood", {0.46F, 0.32F, 0.22F}, 0.45F);
  set.materials[stage_trim] = plain("stage_edge_light", {1.0F, 0.78F, 0.45F}, 0.5F, 0.0F, 1.0F);
  set.materials[rug] = plain("rug", {0.50F, 0.42F, 0.58F}, 0.95F);
  set.materials[backdrop_low] = plain("backdrop_navy", {0.12F, 0.17F, 0.33F}, 0.8F);
  set.materials[backdrop_high] = plain("backdrop_blue", {0.22F, 0.34F, 0.58F}, 0.8F);
  set.materials[light_strip] = plain("backdrop_light_strip", {1.0F, 0.92F, 0.78F}, 0.5F, 0.0F, 1.0F);
  set.materials[screen] = plain("backdrop_screen", {0.32F, 0.62F, 0.80F}, 0.3F, 0.0F, 0.7F);
  set.materials[chair_body] = plain("armchair", {0.86F, 0.80F, 0.68F}, 0.85F);
  set.materials[chair_cushion] = plain("armchair_cushion", {0.80F, 0.37F, 0.26F}, 0.9F);
  set.materials[chair_leg] = plain("armchair_leg", {0.20F, 0.14F, 0.10F}, 0.5F);
  set.materials[table_top] = plain("table_top", {0.93F, 0.92F, 0.89F}, 0.25F);
  set.materials[table_base] = plain("table_base", {0.22F, 0.22F, 0.24F}, 0.4F, 0.8F);
  set.materials[mug_a] = plain("mug_yellow", {0.95F, 0.80F, 0.30F}, 0.3F);
  set.materials[mug_b] = plain("mug_blue", {0.30F, 0.58F, 0.82F}, 0.3F);
  set.materials[audience_seat] = plain("audience_seat", {0.55F, 0.13F, 0.17F}, 0.9F);
  set.materials[riser] = plain("audience_riser", {0.17F, 0.17F, 0.19F}, 0.7F);
  set.materials[truss] = plain("truss", {0.35F, 0.35F, 0.37F}, 0.35F, 0.9F);
  set.materials[fixture] = plain("light_fixture", {0.08F, 0.08F, 0.09F}, 0.5F, 0.3F);
  set.materials[lens] = plain("light_lens", {1.0F, 0.95F, 0.85F}, 0.2F, 0.0F, 1.0F);

  // Floor and stage: a round wooden stage, a glowing edge, a rug under the conversation.
  Mesh room;
  room.name = "floor_and_stage";
  add_box(prim(room, floor_mat), {0.0F, -0.05F, 1.5F}, {7.0F, 0.05F, 6.5F});
  add_cylinder(prim(room, stage_mat), {0.0F, 0.0F, 0.0F}, 3.2F, kStageHeightM - 0.02F, 48);
  add_cylinder(prim(room, stage_trim), {0.0F, kStageHeightM - 0.02F, 0.0F}, 3.22F, 0.02F, 48);
  add_cylinder(prim(room, stage_mat), {0.0F, kStageHeightM - 0.02F, 0.0F}, 3.15F, 0.021F, 48);
  add_cylinder(prim(room, rug), {0.0F, kStageHeightM, 0.15F}, 1.35F, 0.012F, 40);
  set.pieces.push_back({"floor_and_stage", room, -1});

  // Backdrop: a curved wall behind the stage, two tones split by a light strip, vertical strips,
  // and a round screen behind the seats.
  Mesh back;
  back.name = "backdrop";
  const glm::vec3 wall_center{0.0F, 0.0F, 1.2F};
  const float wall_r = 4.6F;
  const float a0 = 180.0F * kDeg - 62.0F * kDeg, a1 = 180.0F * kDeg + 62.0F * kDeg;
  add_arc_wall(prim(back, backdrop_low), wall_center, wall_r, a0, a1, 0.0F, 1.6F, 0.1F, 36);
  add_arc_wall(prim(back, light_strip), wall_center, wall_r - 0.02F, a0, a1, 1.6F, 1.66F, 0.1F, 36);
  add_arc_wall(prim(back, backdrop_high), wall_center, wall_r, a0, a1, 1.66F, 3.6F, 0.1F, 36);
  for (int k = -4; k <= 4; ++k) {
    if (k == 0 || k == -1 || k == 1) continue;  // the screen's place
    const float a = 180.0F * kDeg + static_cast<float>(k) * 12.0F * kDeg;
    const float r = wall_r - 0.03F;
    add_box(prim(back, light_strip), wall_center + glm::vec3(r * std::sin(a), 2.0F, r * std::cos(a)), {0.03F, 1.2F, 0.02F}, a);
  }
  // The screen: a flat disc standing a little in front of the wall, with a dark frame.
  {
    const glm::vec3 c{0.0F, 2.15F, wall_center.z - wall_r + 0.12F};
    const int n = 40;
    for (const auto& [material, radius, dz] : {std::tuple{int{fixture}, 1.05F, 0.0F}, std::tuple{int{screen}, 0.95F, 0.02F}}) {
      Primitive* p = &prim(back, material);
      const auto base = static_cast<std::uint32_t>(p->positions_m.size());
      p->positions_m.push_back(c + glm::vec3(0.0F, 0.0F, dz));
      p->normals.push_back({0.0F, 0.0F, 1.0F});
      for (int k = 0; k < n; ++k) {
        const float a = 2.0F * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(n);
        p->positions_m.push_back(c + glm::vec3(radius * std::cos(a), radius * std::sin(a), dz));
        p->normals.push_back({0.0F, 0.0F, 1.0F});
      }
      for (int k = 0; k < n; ++k)
        p->indices.insert(p->indices.end(), {base, base + 1 + static_cast<std::uint32_t>(k), base + 1 + static_cast<std::uint32_t>((k + 1) % n)});
    }
  }
  set.pieces.push_back({"backdrop", back, -1});

  // Seats (seat_places). An avatar's +z (VRM forward) maps to the seat's forward.
  const std::vector<SeatPlace> places = seat_places(seat_count);
  for (const SeatPlace& place : places) {
    const std::string name = place.name;
    Anchor seat;
    seat.name = name;
    seat.kind = Anchor::Kind::seat;
    seat.position_m = {place.x_m, kStageHeightM, place.z_m};
    seat.rotation = glm::angleAxis(place.yaw_rad, glm::vec3(0.0F, 1.0F, 0.0F));
    set.anchors.push_back(seat);
    const int seat_index = static_cast<int>(set.anchors.size() - 1);
    Anchor hips;
    hips.name = name + "_hips";
    hips.kind = Anchor::Kind::seat_hips;
    hips.position_m = {0.0F, kSeatHeightM + 0.06F, -0.02F};  // where a seated avatar's hips bone sits
    hips.parent = seat_index;
    set.anchors.push_back(hips);
    const std::string chair = "armchair_" + name.substr(name.size() - 1);
    set.pieces.push_back({chair, armchair(chair.c_str()), seat_index});
  }

  // A low round table between the seats, a little toward the audience, with two mugs.
  Mesh table;
  table.name = "table";
  const glm::vec3 table_at{0.0F, kStageHeightM, seat_count == 2 ? 0.42F : 0.85F};
  add_cylinder(prim(table, table_base), table_at, 0.16F, 0.02F, 24);
  add_cylinder(prim(table, table_base), table_at, 0.035F, 0.38F, 12);
  add_cylinder(prim(table, table_top), table_at + glm::vec3(0.0F, 0.38F, 0.0F), 0.36F, 0.03F, 36);
  add_cylinder(prim(table, mug_a), table_at + glm::vec3(-0.16F, 0.41F, -0.05F), 0.04F, 0.09F, 16);
  add_cylinder(prim(table, mug_b), table_at + glm::vec3(0.17F, 0.41F, 0.02F), 0.04F, 0.09F, 16);
  set.pieces.push_back({"table", table, -1});

  // The audience: three stepped rows of seats facing the stage.
  Mesh audience;
  audience.name = "audience";
  for (int row = 0; row < 3; ++row) {
    const float z = 4.0F + 0.9F * static_cast<float>(row);
    const float y = 0.25F * static_cast<float>(row);
    if (row > 0) add_box(prim(audience, riser), {0.0F, 0.5F * y, z}, {3.3F, 0.5F * y, 0.45F});
    const int seats = 7 + row;
    for (int k = 0; k < seats; ++k) {
      const float x = (static_cast<float>(k) - 0.5F * static_cast<float>(seats - 1)) * 0.8F;
      add_box(prim(audience, audience_seat), {x, y + 0.22F, z - 0.05F}, {0.25F, 0.22F, 0.23F});
      add_box(prim(audience, audience_seat), {x, y + 0.62F, z + 0.2F}, {0.25F, 0.25F, 0.05F});
    }
  }
  set.pieces.push_back({"audience", audience, -1});

  // Lights: a truss above the stage's front with fixtures, and the lights they hold.
  Mesh rig;
  rig.name = "lighting_rig";
  add_box(prim(rig, truss), {0.0F, 3.4F, 2.2F}, {3.4F, 0.08F, 0.08F});
  add_box(prim(rig, truss), {0.0F, 3.6F, -2.2F}, {2.6F, 0.08F, 0.08F});
  struct Fixture { const char* name; glm::vec3 at_m; glm::vec3 aim_m; StudioLight::Type type; glm::vec3 color; float intensity; float cone_deg; };
  auto head = [&](std::size_t k) { return glm::vec3(places[k].x_m, 1.25F, places[k].z_m); };
  const glm::vec3 head_a = head(0), head_b = head(1);
  std::vector<Fixture> fixtures = {
      {"key_light_a", {1.6F, 3.25F, 2.2F}, head_a, StudioLight::Type::spot, {1.0F, 0.95F, 0.88F}, 900.0F, 22.0F},
      {"key_light_b", {-1.6F, 3.25F, 2.2F}, head_b, StudioLight::Type::spot, {1.0F, 0.95F, 0.88F}, 900.0F, 22.0F},
      {"fill_light", {0.0F, 3.25F, 2.2F}, {0.0F, 0.8F, 0.2F}, StudioLight::Type::spot, {0.85F, 0.9F, 1.0F}, 450.0F, 40.0F},
      {"back_light_a", {-1.2F, 3.45F, -2.2F}, head_a, StudioLight::Type::spot, {0.8F, 0.85F, 1.0F}, 600.0F, 18.0F},
      {"back_light_b", {1.2F, 3.45F, -2.2F}, head_b, StudioLight::Type::spot, {0.8F, 0.85F, 1.0F}, 600.0F, 18.0F},
  };
  if (seat_count == 3) {  // the third seat's key from the front, a little to its side, and a back light
    fixtures.push_back({"key_light_c", {0.8F, 3.25F, 2.2F}, head(2), StudioLight::Type::spot, {1.0F, 0.95F, 0.88F}, 900.0F, 22.0F});
    fixtures.push_back({"back_light_c", {0.0F, 3.55F, -2.2F}, head(2), StudioLight::Type::spot, {0.8F, 0.85F, 1.0F}, 600.0F, 18.0F});
  }
  for (const Fixture& f : fixtures) {
    StudioLight light;
    light.name = f.name;
    light.type = f.type;
    light.color = f.color;
    light.intensity = f.intensity;
    light.range_m = 0.0F;
    light.outer_cone_rad = f.cone_deg * kDeg;
    light.inner_cone_rad = 0.6F * f.cone_deg * kDeg;
    set.lights.push_back(light);
    Anchor a;
    a.name = f.name;
    a.kind = Anchor::Kind::light;
    a.position_m = f.at_m;
    a.rotation = glm::quatLookAtRH(glm::normalize(f.aim_m - f.at_m), glm::vec3(0.0F, 1.0F, 0.0F));
    a.light = static_cast<int>(set.lights.size() - 1);
    set.anchors.push_back(a);
    // The fixture: a can hanging from the truss, its lens toward the aim.
    const glm::vec3 dir = glm::normalize(f.aim_m - f.at_m);
    add_box(prim(rig, fixture), f.at_m + glm::vec3(0.0F, 0.08F, 0.0F), {0.02F, 0.08F, 0.02F});
    add_box(prim(rig, fixture), f.at_m, {0.11F, 0.11F, 0.11F});
    add_box(prim(rig, lens), f.at_m + dir * 0.115F, {0.075F, 0.075F, 0.075F});
  }
  {
    StudioLight ambient;
    ambient.name = "house_light";
    ambient.type = StudioLight::Type::directional;
    ambient.color = {0.9F, 0.92F, 1.0F};
    ambient.intensity = 2.0F;
    set.lights.push_back(ambient);
    Anchor a;
    a.name = "house_light";
    a.kind = Anchor::Kind::light;
    a.position_m = {0.0F, 6.0F, 4.0F};
    a.rotation = glm::quatLookAtRH(glm::normalize(glm::vec3(0.2F, -1.0F, -0.5F)), glm::vec3(0.0F, 1.0F, 0.0F));
    a.light = static_cast<int>(set.lights.size() - 1);
    set.anchors.push_back(a);
  }
  set.pieces.push_back({"lighting_rig", rig, -1});

  // Broadcast cameras: nodes whose −z looks at the shot (glTF cameras, 16:9).
  const glm::vec3 mid{0.0F, 1.05F, seat_count == 2 ? 0.0F : -0.05F};
  struct Cam { const char* name; glm::vec3 at_m; glm::vec3 look_m; float yfov_deg; };
  std::vector<Cam> cams = {
      {"camera_wide", {0.0F, 1.9F, 6.2F}, {0.0F, 1.0F, 0.0F}, 40.0F},
      // With three seats the group shot: a little wider, so all three fit.
      {"camera_twoshot", {0.0F, 1.25F, 3.2F}, mid, seat_count == 2 ? 30.0F : 36.0F},
      // Each close-up looks at its seat's face from the partner's side of the audience.
      {"camera_closeup_a", head_a + glm::vec3(1.5F, 0.05F, 1.5F), head_a, 18.0F},
      {"camera_closeup_b", head_b + glm::vec3(-1.5F, 0.05F, 1.5F), head_b, 18.0F},
  };
  if (seat_count == 3) cams.push_back({"camera_closeup_c", head(2) + glm::vec3(0.0F, 0.05F, 2.1F), head(2), 18.0F});
  for (const Cam& c : cams) {
    Anchor a;
    a.name = c.name;
    a.kind = Anchor::Kind::camera;
    a.position_m = c.at_m;
    a.rotation = glm::quatLookAtRH(glm::normalize(c.look_m - c.at_m), glm::vec3(0.0F, 1.0F, 0.0F));
    a.yfov_rad = c.yfov_deg * kDeg;
    set.anchors.push_back(a);
  }
  return set;
}

}  // namespace mesen::assets
