// Eyes, eyelids, brows and mouth, built explicitly (they are finer than the body's mesh).
// Eyelids close by linear morphs, so a lid vertex moves on a chord, not an arc; the closed lid
// bulges out just enough that every chord stays clear of the eyeball (see lid_closed_radius).
#include "face.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

#include "skin_weights.hpp"

namespace mesen::assets {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0F;

glm::vec3 direction(float azimuth_rad, float elevation_rad) {
  return {std::sin(azimuth_rad) * std::cos(elevation_rad), std::sin(elevation_rad),
          std::cos(azimuth_rad) * std::cos(elevation_rad)};
}

void add_quad_grid(Primitive& prim, int base, int columns, int rows) {
  // Vertices laid out row-major, (rows+1)×(columns+1); wound counter-clockwise seen from +z
  // when rows go down (−y) and columns go toward +x.
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const auto v = [&](int rr, int cc) { return static_cast<std::uint32_t>(base + rr * (columns + 1) + cc); };
      prim.indices.insert(prim.indices.end(), {v(r, c), v(r + 1, c), v(r + 1, c + 1), v(r, c), v(r + 1, c + 1), v(r, c + 1)});
    }
}

// A band of a sphere about +z, polar angle theta0..theta1 (0 = straight ahead).
void add_sphere_band(Primitive& prim, glm::vec3 center_m, float radius_m, float theta0_rad, float theta1_rad, int rings,
                     int segments, int joint) {
  const int base = static_cast<int>(prim.positions_m.size());
  for (int r = 0; r <= rings; ++r) {
    const float theta = theta0_rad + (theta1_rad - theta0_rad) * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      // Going round clockwise seen from the front keeps the winding outward with rings going back.
      const float phi = -2.0F * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      prim.positions_m.push_back(center_m + radius_m * n);
      prim.normals.push_back(n);
      prim.influences.push_back(rigid_influence(joint));
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const auto v = [&](int rr, int ss) { return static_cast<std::uint32_t>(base + rr * (segments + 1) + ss); };
      prim.indices.insert(prim.indices.end(), {v(r, s), v(r, s + 1), v(r + 1, s + 1), v(r, s), v(r + 1, s + 1), v(r + 1, s)});
    }
}

struct LidShape {
  float azimuth_deg = 78.0F;  // half the horizontal extent
  float top_deg = 80.0F;      // where the lid starts (hidden under the brow skin)
  float open_edge_deg = 33.0F;
  float closed_edge_deg = -30.0F;
  float radius_open = 1.16F;  // in eyeball radii
};

// The radius a closed lid row needs so that the chord from its open position (at angle
// travel_rad away) stays 4 % clear of the eyeball: (R_open + R_closed)/2 · cos(travel/2) ≥ 1.04.
float lid_closed_radius(const LidShape& shape, float travel_rad) {
  return std::max(shape.radius_open, 2.08F / std::cos(0.5F * travel_rad) - shape.radius_open);
}

}  // namespace

float surface_z_m(const Body& body, float x_m, float y_m, float z_from_m) {
  float z = z_from_m;
  const float step_m = 0.002F;
  float prev = body.distance({x_m, y_m, z});
  for (int k = 0; k < 400 && prev > 0.0F; ++k) {
    const float d = body.distance({x_m, y_m, z - step_m});
    if (d <= 0.0F) {
      float hi = z, lo = z - step_m;  // hi outside, lo inside
      for (int it = 0; it < 20; ++it) {
        const float mid = 0.5F * (hi + lo);
        (body.distance({x_m, y_m, mid}) > 0.0F ? hi : lo) = mid;
      }
      return 0.5F * (hi + lo);
    }
    z -= step_m;
    prev = d;
  }
  return z;
}

Mesh make_eyes(const Landmarks& lm, const Skeleton& sk) {
  Mesh mesh;
  mesh.name = "eyes";
  Primitive white, iris, pupil, light;
  white.material = slot_index(Slot::eye_white);
  iris.material = slot_index(Slot::iris);
  pupil.material = slot_index(Slot::pupil);
  light.material = slot_index(Slot::catchlight);
  const float r = lm.eye_radius_m;
  const float pupil_deg = 15.0F, iris_deg = 36.0F;
  for (const float side : {1.0F, -1.0F}) {
    const int joint = sk.index(side > 0.0F ? "leftEye" : "rightEye");
    const glm::vec3 c = lm.left_eye_m * glm::vec3(side, 1.0F, 1.0F);
    add_sphere_band(pupil, c, r, 0.0F, pupil_deg * kDeg, 2, 24, joint);
    add_sphere_band(iris, c, r, pupil_deg * kDeg, iris_deg * kDeg, 3, 24, joint);
    add_sphere_band(white, c, r, iris_deg * kDeg, 150.0F * kDeg, 6, 24, joint);
    // Two catch-lights up and to the left, the same on both eyes (one key light), just proud
    // of the cornea: the spark that makes a toon eye read as alive.
    const struct { float az_deg, el_deg, size; } spots[] = {{-13.0F, 14.0F, 0.2F}, {10.0F, -12.0F, 0.09F}};
    for (const auto& spot : spots) {
      const glm::vec3 n = direction(spot.az_deg * kDeg, spot.el_deg * kDeg);
      const glm::vec3 t = glm::normalize(glm::cross(glm::vec3(0.0F, 1.0F, 0.0F), n));
      const glm::vec3 b = glm::cross(n, t);
      const int base = static_cast<int>(light.positions_m.size());
      const glm::vec3 center = c + n * (r * 1.012F);
      light.positions_m.push_back(center);
      for (int k = 0; k < 10; ++k) {
        const float a = 2.0F * std::numbers::pi_v<float> * static_cast<float>(k) / 10.0F;
        light.positions_m.push_back(center + r * spot.size * (std::cos(a) * t + std::sin(a) * b));
      }
      for (int k = 0; k <= 10; ++k) {
        light.normals.push_back(n);
        light.influences.push_back(rigid_influence(joint));
      }
      for (int k = 0; k < 10; ++k)
        light.indices.insert(light.indices.end(), {static_cast<std::uint32_t>(base), static_cast<std::uint32_t>(base + 1 + k),
                                                   static_cast<std::uint32_t>(base + 1 + (k + 1) % 10)});
    }
  }
  mesh.primitives = {white, iris, pupil, light};
  return mesh;
}

Mesh make_eyelids(const Landmarks& lm, const Skeleton& sk, const Body& body) {
  Mesh mesh;
  mesh.name = "eyelids";
  mesh.target_names = {"blink", "blinkLeft", "blinkRight", "browsUp", "browsAngry", "browsSad"};
  constexpr int kTargets = static_cast<int>(LidTarget::count);
  const int head = sk.index("head");
  const float r = lm.eye_radius_m;
  const LidShape shape;
  Primitive lids, lashes, brows;
  lids.material = slot_index(Slot::skin);
  lashes.material = slot_index(Slot::lash);
  brows.material = slot_index(Slot::hair);
  for (Primitive* p : {&lids, &lashes, &brows}) p->target_deltas_m.resize(kTargets);

  auto push = [&](Primitive& prim, glm::vec3 open_m, glm::vec3 normal, glm::vec3 closed_m, float side, glm::vec3 brow_delta_m) {
    prim.positions_m.push_back(open_m);
    prim.normals.push_back(normal);
    prim.influences.push_back(rigid_influence(head));
    const glm::vec3 blink = closed_m - open_m;
    prim.target_deltas_m[0].push_back(blink);
    prim.target_deltas_m[1].push_back(side > 0.0F ? blink : glm::vec3(0.0F));
    prim.target_deltas_m[2].push_back(side < 0.0F ? blink : glm::vec3(0.0F));
    prim.target_deltas_m[3].push_back(brow_delta_m);
    for (int t = static_cast<int>(LidTarget::brows_angry); t < kTargets; ++t)  // the brows' alone
      prim.target_deltas_m[static_cast<std::size_t>(t)].push_back(glm::vec3(0.0F));
  };

  const int columns = 16;
  for (const float side : {1.0F, -1.0F}) {
    const glm::vec3 c = lm.left_eye_m * glm::vec3(side, 1.0F, 1.0F);
    // Upper lid: rows from the hidden top down to the edge; the lash line continues it.
    int lid_rows = 6, lash_rows = 2;
    const float lash_deg = 7.0F;
    auto lid_vertex = [&](Primitive& prim, float az_deg, float open_deg, float closed_deg, float radius_scale) {
      const float travel_rad = (open_deg - closed_deg) * kDeg;
      const float r_open = shape.radius_open * radius_scale * r;
      const float r_closed = lid_closed_radius(shape, travel_rad) * radius_scale * r;
      const glm::vec3 d_open = direction(az_deg * kDeg, open_deg * kDeg);
      const glm::vec3 d_closed = direction(az_deg * kDeg, closed_deg * kDeg);
      push(prim, c + r_open * d_open, d_open, c + r_closed * d_closed, side, glm::vec3(0.0F));
    };
    for (auto [prim, rows, scale] : {std::tuple{&lids, lid_rows, 1.0F}, std::tuple{&lashes, lash_rows, 1.012F}}) {
      const int base = static_cast<int>(prim->positions_m.size());
      for (int row = 0; row <= rows; ++row) {
        const float v = static_cast<float>(row) / static_cast<float>(rows);
        float open_deg, closed_deg;
        if (prim == &lids) {
          open_deg = shape.top_deg + v * (shape.open_edge_deg - shape.top_deg);
          closed_deg = shape.top_deg + v * (shape.closed_edge_deg - shape.top_deg);
        } else {
          open_deg = shape.open_edge_deg + lash_deg * (1.0F - v);
          closed_deg = shape.closed_edge_deg + lash_deg * (1.0F - v);
        }
        for (int col = 0; col <= columns; ++col) {
          // Columns run toward +x for both eyes; the lash thickens toward the outer corner (+x
          // on the left eye, −x on the right), as drawn eyeliner does.
          const float u = static_cast<float>(col) / static_cast<float>(columns);
          const float az_deg = -shape.azimuth_deg + 2.0F * shape.azimuth_deg * u;
          float o = open_deg, cl = closed_deg;
          if (prim == &lashes) {
            const float outer = std::max(0.0F, side * (u - 0.5F) * 2.0F);  // 0 inner .. 1 outer
            o += lash_deg * 0.6F * outer * (1.0F - v);
            cl += lash_deg * 0.6F * outer * (1.0F - v);
          }
          lid_vertex(*prim, az_deg, o, cl, scale);
        }
      }
      add_quad_grid(*prim, base, columns, rows);
    }
    // Lower lid: static, from under the eye up to its edge, a little inside the upper lid's
    // sphere so the closed upper lid lies over it.
    {
      const int rows = 4;
      const int base = static_cast<int>(lids.positions_m.size());
      const float top_deg = -28.0F, bottom_deg = -80.0F;
      for (int row = 0; row <= rows; ++row) {
        const float el_deg = top_deg + (bottom_deg - top_deg) * static_cast<float>(row) / static_cast<float>(rows);
        for (int col = 0; col <= columns; ++col) {
          const float u = static_cast<float>(col) / static_cast<float>(columns);
          const float az_deg = -shape.azimuth_deg + 2.0F * shape.azimuth_deg * u;
          const glm::vec3 d = direction(az_deg * kDeg, el_deg * kDeg);
          const glm::vec3 p = c + 1.12F * r * d;
          push(lids, p, d, p, side, glm::vec3(0.0F));
        }
      }
      add_quad_grid(lids, base, columns, rows);
    }
    // Brow: a tapered arc on the skin above the eye. It dips a little with a blink and rises
    // for surprise; anger pulls its inner end down and in (a frown's knit), sadness lifts the
    // inner end and lets the outer end fall (the oblique brow of grief).
    {
      const float hr = lm.head_radius_m;
      const int segments = 10;
      const int base = static_cast<int>(brows.positions_m.size());
      for (int k = 0; k <= segments; ++k) {
        const float u = static_cast<float>(k) / static_cast<float>(segments);  // inner .. outer
        const float x = side * (0.14F + 0.42F * u) * hr;
        const float arch = 0.05F * hr * (1.0F - (2.0F * u - 0.8F) * (2.0F * u - 0.8F));
        const float y_mid = lm.left_eye_m.y + 2.05F * r + arch - 0.02F * hr * u;
        const float half_m = (0.035F - 0.02F * u) * hr;
        const float inner = 1.0F - u;
        const glm::vec2 angry_m{-side * 0.14F * r * inner, (-0.45F * inner + 0.12F * u) * r};
        const glm::vec2 sad_m{-side * 0.06F * r * inner, (0.36F * inner - 0.10F * u) * r};
        for (const float dy : {half_m, -half_m}) {
          const float y = y_mid + dy;
          const float z = surface_z_m(body, x, y, lm.head_center_m.z + 2.0F * hr) + 0.0015F;
          const glm::vec3 p{x, y, z};
          // The knit brows stay on the skin: each moved vertex is put back on the surface.
          auto on_skin = [&](glm::vec2 d_m) {
            const glm::vec2 q = glm::vec2(x, y) + d_m;
            return glm::vec3(q, surface_z_m(body, q.x, q.y, lm.head_center_m.z + 2.0F * hr) + 0.0015F) - p;
          };
          const glm::vec3 blink_dip{0.0F, -0.15F * r, 0.0F};
          const glm::vec3 up{0.0F, 0.25F * r, 0.0F};
          brows.positions_m.push_back(p);
          brows.normals.push_back(glm::vec3(0.0F, 0.0F, 1.0F));
          brows.influences.push_back(rigid_influence(head));
          brows.target_deltas_m[0].push_back(blink_dip);
          brows.target_deltas_m[1].push_back(side > 0.0F ? blink_dip : glm::vec3(0.0F));
          brows.target_deltas_m[2].push_back(side < 0.0F ? blink_dip : glm::vec3(0.0F));
          brows.target_deltas_m[3].push_back(up);
          brows.target_deltas_m[4].push_back(on_skin(angry_m));
          brows.target_deltas_m[5].push_back(on_skin(sad_m));
        }
      }
      for (int k = 0; k < segments; ++k) {
        const auto v = [&](int kk, int e) { return static_cast<std::uint32_t>(base + 2 * kk + e); };
        if (side > 0.0F)
          brows.indices.insert(brows.indices.end(), {v(k, 0), v(k, 1), v(k + 1, 1), v(k, 0), v(k + 1, 1), v(k + 1, 0)});
        else
          brows.indices.insert(brows.indices.end(), {v(k, 0), v(k + 1, 1), v(k, 1), v(k, 0), v(k + 1, 0), v(k + 1, 1)});
      }
    }
  }
  mesh.primitives = {lids, lashes, brows};
  return mesh;
}

namespace {

struct MouthShape {
  float width = 0.30F;     // in head radii
  float upper = 0.01F;     // opening above the lip line
  float lower = 0.015F;    // opening below it
  float smile = 0.035F;    // corners lifted
};

// Neutral, then the targets in MouthTarget order. Shapes after the usual anime mouth charts:
// aa tall, ih wide and narrow, ou small and round, ee wide, oh round and open.
constexpr MouthShape kMouthShapes[] = {
    {0.30F, 0.010F, 0.015F, 0.035F},  // neutral: a small closed smile
    {0.34F, 0.07F, 0.24F, 0.02F},     // aa
    {0.42F, 0.03F, 0.08F, 0.05F},     // ih
    {0.15F, 0.06F, 0.08F, 0.0F},      // ou
    {0.42F, 0.05F, 0.13F, 0.03F},     // ee
    {0.24F, 0.08F, 0.17F, 0.0F},      // oh
    {0.40F, 0.02F, 0.10F, 0.09F},     // smile
    {0.26F, 0.008F, 0.012F, -0.05F},  // frown: narrower, corners down
    {0.36F, 0.03F, 0.08F, -0.04F},    // grimace: wide and tense, corners down, teeth showing
};

}  // namespace

Mesh make_mouth(const Landmarks& lm, const Skeleton& sk, const Body& body) {
  Mesh mesh;
  mesh.name = "mouth";
  mesh.target_names = {"aa", "ih", "ou", "ee", "oh", "smile", "frown", "grimace"};
  constexpr int kTargets = static_cast<int>(MouthTarget::count);
  const int head = sk.index("head");
  const float hr = lm.head_radius_m;
  const int n = 12;  // columns across the mouth

  // Upper and lower rims as functions of u in [−1, 1] across the mouth.
  auto rim = [&](const MouthShape& m, float u, bool upper) {
    const float across = std::sqrt(std::max(0.0F, 1.0F - u * u));
    const float x = 0.5F * m.width * hr * u;
    const float lift = m.smile * hr * u * u;
    const float y = lm.mouth_y_m + lift + (upper ? m.upper : -m.lower) * hr * across;
    return glm::vec2(x, y);
  };
  auto on_face = [&](glm::vec2 xy, float lift_m) {
    return glm::vec3(xy, surface_z_m(body, xy.x, xy.y, lm.head_center_m.z + 2.0F * hr) + lift_m);
  };
  Primitive inside, teeth;
  inside.material = slot_index(Slot::mouth);
  teeth.material = slot_index(Slot::teeth);
  for (Primitive* p : {&inside, &teeth}) p->target_deltas_m.resize(kTargets);
  auto add_column_pair = [&](Primitive& prim, auto&& top_of, auto&& bottom_of, float lift_m) {
    const int base = static_cast<int>(prim.positions_m.size());
    for (int k = 0; k <= n; ++k) {
      const float u = -1.0F + 2.0F * static_cast<float>(k) / static_cast<float>(n);
      for (const bool top : {true, false}) {
        const glm::vec3 rest = on_face(top ? top_of(kMouthShapes[0], u) : bottom_of(kMouthShapes[0], u), lift_m);
        prim.positions_m.push_back(rest);
        prim.normals.push_back(glm::vec3(0.0F, 0.0F, 1.0F));
        prim.influences.push_back(rigid_influence(head));
        for (int t = 0; t < kTargets; ++t) {
          const MouthShape& m = kMouthShapes[t + 1];
          prim.target_deltas_m[static_cast<std::size_t>(t)].push_back(on_face(top ? top_of(m, u) : bottom_of(m, u), lift_m) - rest);
        }
      }
    }
    for (int k = 0; k < n; ++k) {
      const auto v = [&](int kk, int bottom) { return static_cast<std::uint32_t>(base + 2 * kk + bottom); };
      prim.indices.insert(prim.indices.end(), {v(k, 0), v(k, 1), v(k + 1, 1), v(k, 0), v(k + 1, 1), v(k + 1, 0)});
    }
  };
  add_column_pair(inside, [&](const MouthShape& m, float u) { return rim(m, u, true); },
                  [&](const MouthShape& m, float u) { return rim(m, u, false); }, 0.0012F);
  // Upper teeth: a band hanging from the upper rim, a fifth of the opening deep, narrower.
  add_column_pair(teeth, [&](const MouthShape& m, float u) { return rim(m, u * 0.85F, true); },
                  [&](const MouthShape& m, float u) {
                    return glm::mix(rim(m, u * 0.85F, true), rim(m, u * 0.85F, false), 0.2F);
                  },
                  0.0015F);
  mesh.primitives = {inside, teeth};
  return mesh;
}

}  // namespace mesen::assets
