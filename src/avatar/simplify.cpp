// Half-edge collapses by quadric error, restricted to keep skinning, borders and attributes
// (simplify.hpp). Each free vertex keeps its cheapest allowed collapse in a heap; a collapse
// renumbers the stamps of the vertices round it, which makes their old entries stale.
#include "mesen/avatar/simplify.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "mesen/avatar/pose.hpp"

namespace mesen::avatar {
namespace {

// Σ (n·p + d)² over the planes of the original triangles a vertex gathered, one each (not
// weighted by area, so its root is at least the largest of the distances), as a symmetric 4×4
// matrix's ten entries.
struct Quadric {
  std::array<double, 10> q{};

  void add_plane(glm::dvec3 n, double d) {
    const std::array<double, 10> terms{n.x * n.x, n.x * n.y, n.x * n.z, n.x * d, n.y * n.y,
                                       n.y * n.z, n.y * d,   n.z * n.z, n.z * d, d * d};
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += terms[i];
  }
  void add(const Quadric& other) {
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += other.q[i];
  }
  // The sum of squared distances from p to those planes.
  double squared_distances(glm::dvec3 p) const {
    const double x = p.x, y = p.y, z = p.z;
    const double e = q[0] * x * x + 2.0 * q[1] * x * y + 2.0 * q[2] * x * z + 2.0 * q[3] * x + q[4] * y * y +
                     2.0 * q[5] * y * z + 2.0 * q[6] * y + q[7] * z * z + 2.0 * q[8] * z + q[9];
    return std::max(e, 0.0);
  }
};

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    return (std::size_t{k.x} * 73856093u) ^ (std::size_t{k.y} * 19349663u) ^ (std::size_t{k.z} * 83492791u);
  }
};

// The L1 distance between two vertices' weights over the joints either names.
float weight_difference(const FourInfluences& f, std::uint32_t a, std::uint32_t b) {
  if (f.joints.empty()) return 0.0f;
  const auto weight_of = [&f](std::uint32_t v, std::uint16_t joint) {
    float w = 0.0f;
    for (int k = 0; k < 4; ++k)
      if (f.joints[v][k] == joint) w += f.weights[v][k];
    return w;
  };
  float difference = 0.0f;
  for (int k = 0; k < 4; ++k) {
    const std::uint16_t joint = f.joints[a][k];
    bool seen = false;  // the same joint twice in one vertex's four counts once
    for (int j = 0; j < k; ++j) seen |= f.joints[a][j] == joint;
    if (!seen) difference += std::abs(weight_of(a, joint) - weight_of(b, joint));
  }
  for (int k = 0; k < 4; ++k) {  // b's joints that a does not name at all
    const std::uint16_t joint = f.joints[b][k];
    bool counted = false;
    for (int j = 0; j < k; ++j) counted |= f.joints[b][j] == joint;
    for (int j = 0; j < 4; ++j) counted |= f.joints[a][j] == joint;
    if (!counted) difference += weight_of(b, joint);
  }
  return difference;
}

struct Candidate {
  double cost;
  std::uint32_t from, onto, stamp;
  bool operator>(const Candidate& other) const { return cost > other.cost; }
};

class Simplifier {
 public:
  Simplifier(const Primitive& prim, const std::vector<std::uint32_t>& indices, const SimplifyLimits& limits)
      : prim_(prim), limits_(limits), influences_(four_strongest_influences(prim)) {
    const std::size_t n = prim.positions_m.size();
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) tris_.push_back({indices[t], indices[t + 1], indices[t + 2]});
    tri_alive_.assign(tris_.size(), 1);
    vertex_tris_.resize(n);
    locked_.assign(n, 0);
    stamp_.assign(n, 0);
    quadrics_.resize(n);
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      for (const std::uint32_t v : tris_[t]) vertex_tris_[v].push_back(t);
    lock_seams_and_borders();
    gather_quadrics();
  }

  std::vector<std::uint32_t> run() {
    for (std::uint32_t u = 0; u < locked_.size(); ++u) push_candidate(u);
    while (!heap_.empty()) {
      const Candidate c = heap_.top();
      heap_.pop();
      if (vertex_tris_[c.from].empty() || c.stamp != stamp_[c.from]) continue;
      if (vertex_tris_[c.onto].empty() || !collapse_allowed(c.from, c.onto)) {
        ++stamp_[c.from];
        push_candidate(c.from);
        continue;
      }
      collapse(c.from, c.onto);
    }
    std::vector<std::uint32_t> out;
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (tri_alive_[t]) out.insert(out.end(), tris_[t].begin(), tris_[t].end());
    return out;
  }

 private:
  glm::dvec3 position(std::uint32_t v) const { return glm::dvec3(prim_.positions_m[v]); }

  // Vertices that share a position (seams) and the ends of edges not shared by exactly two
  // triangles (borders, non-manifold edges) stay; so do the corners of degenerate triangles.
  void lock_seams_and_borders() {
    std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> first_at;
    std::vector<std::uint32_t> welded(prim_.positions_m.size());
    for (std::uint32_t v = 0; v < welded.size(); ++v) {
      const glm::vec3 p = prim_.positions_m[v] + glm::vec3(0.0f);  // −0 and +0 alike
      const PositionKey key{std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y), std::bit_cast<std::uint32_t>(p.z)};
      const auto [it, fresh] = first_at.try_emplace(key, v);
      welded[v] = it->second;
      if (!fresh) locked_[v] = locked_[it->second] = 1;
    }
    std::unordered_map<std::uint64_t, std::uint32_t> edge_uses;
    const auto edge_key = [&welded](std::uint32_t a, std::uint32_t b) {
      const std::uint32_t x = welded[a], y = welded[b];
      return (std::uint64_t{std::min(x, y)} << 32) | std::max(x, y);
    };
    for (const auto& t : tris_)
      for (int k = 0; k < 3; ++k) ++edge_uses[edge_key(t[k], t[(k + 1) % 3])];
    for (const auto& t : tris_) {
      const bool degenerate = welded[t[0]] == welded[t[1]] || welded[t[1]] == welded[t[2]] || welded[t[0]] == welded[t[2]];
      for (int k = 0; k < 3; ++k)
        if (degenerate || edge_uses[edge_key(t[k], t[(k + 1) % 3])] != 2) locked_[t[k]] = locked_[t[(k + 1) % 3]] = 1;
    }
  }

  void gather_quadrics() {
    for (const auto& t : tris_) {
      const glm::dvec3 a = position(t[0]), b = position(t[1]), c = position(t[2]);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      const double twice_area = glm::length(cross);
      if (!(twice_area > 0.0)) continue;
      const glm::dvec3 n = cross / twice_area;
      for (const std::uint32_t v : t) quadrics_[v].add_plane(n, -glm::dot(n, a));
    }
  }

  // The distinct other vertices of v's triangles, into out.
  void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (const std::uint32_t t : vertex_tris_[v])
      for (const std::uint32_t w : tris_[t])
        if (w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }

  // Whether an edge from a to b stays within the error when a joint between them bends: linear
  // blend skinning bends an edge whose ends' weights differ by Δw (L1) and lie L apart; its
  // middle leaves the ends' line by at most Δw L sin(θ/2) / 4 for joints turned θ apart, and
  // 0.45 Δw L keeps that under the error with room for the triangle between edges.
  bool bends_straight(std::uint32_t a, std::uint32_t b) const {
    if (!limits_.follow_skin_weights) return true;
    const float difference = weight_difference(influences_, a, b);
    if (difference == 0.0f) return true;
    if (difference > limits_.max_weight_difference) return false;
    const double length_m = glm::length(position(a) - position(b));
    return 0.45 * double(difference) * length_m <= double(limits_.max_error_m);
  }

  double collapse_cost(std::uint32_t from, std::uint32_t onto) const {
    Quadric q = quadrics_[from];
    q.add(quadrics_[onto]);
    return q.squared_distances(position(onto));
  }

  // u's cheapest allowed collapse, if any is within the limits, onto the heap.
  void push_candidate(std::uint32_t u) {
    if (locked_[u] || vertex_tris_[u].empty()) return;
    neighbours(u, around_u_);
    const double max_cost = double(limits_.max_error_m) * double(limits_.max_error_m);
    choices_.clear();
    for (const std::uint32_t v : around_u_) {
      if (!bends_straight(u, v)) continue;
      const double cost = collapse_cost(u, v);
      if (cost <= max_cost) choices_.emplace_back(cost, v);
    }
    std::sort(choices_.begin(), choices_.end());
    for (const auto& [cost, v] : choices_)
      if (collapse_allowed(u, v)) {
        heap_.push({cost, u, v, stamp_[u]});
        return;
      }
  }

  // The link condition (the edge's two triangles are all u and v share, so the surface stays a
  // manifold), no triangle turned over or squashed, and u's attributes still found where u was.
  bool collapse_allowed(std::uint32_t u, std::uint32_t v) {
    neighbours(u, around_u_);
    neighbours(v, around_v_);
    int shared = 0;
    for (const std::uint32_t w : around_u_) shared += std::find(around_v_.begin(), around_v_.end(), w) != around_v_.end();
    if (shared != 2) return false;
    // Every edge the collapse makes bends as a straight one would, so no chain of collapses can
    // stretch a triangle across a joint.
    for (const std::uint32_t w : around_u_)
      if (w != v && !bends_straight(v, w)) return false;
    const glm::dvec3 pu = position(u), pv = position(v);
    double best_inside = -1e30;
    std::array<std::uint32_t, 3> best_tri{};
    glm::dvec3 best_bary{};
    for (const std::uint32_t t : vertex_tris_[u]) {
      const auto& tri = tris_[t];
      if (tri[0] == v || tri[1] == v || tri[2] == v) continue;
      std::array<glm::dvec3, 3> p{position(tri[0]), position(tri[1]), position(tri[2])};
      const glm::dvec3 before = glm::cross(p[1] - p[0], p[2] - p[0]);
      std::array<std::uint32_t, 3> moved = tri;
      for (int k = 0; k < 3; ++k)
        if (moved[k] == u) {
          moved[k] = v;
          p[k] = pv;
        }
      const glm::dvec3 after = glm::cross(p[1] - p[0], p[2] - p[0]);
      const double before_len = glm::length(before), after_len = glm::length(after);
      if (!(after_len > 1e-3 * before_len) || glm::dot(before, after) < 0.5 * before_len * after_len) return false;
      // Where u was, seen in this new triangle: its barycentric coordinates in the triangle's plane.
      const glm::dvec3 e0 = p[1] - p[0], e1 = p[2] - p[0], d = pu - p[0];
      const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
      const double d20 = glm::dot(d, e0), d21 = glm::dot(d, e1);
      const double det = d00 * d11 - d01 * d01;
      if (!(det > 0.0)) continue;
      const double b1 = (d11 * d20 - d01 * d21) / det, b2 = (d00 * d21 - d01 * d20) / det;
      const glm::dvec3 bary{1.0 - b1 - b2, b1, b2};
      const double inside = std::min({bary.x, bary.y, bary.z});
      if (inside > best_inside) {
        best_inside = inside;
        best_tri = moved;
        best_bary = glm::max(bary, glm::dvec3(0.0)) / std::max(1e-12, glm::dot(glm::max(bary, glm::dvec3(0.0)), glm::dvec3(1.0)));
      }
    }
    if (best_inside == -1e30) return false;
    return attributes_kept(u, best_tri, best_bary);
  }

  bool attributes_kept(std::uint32_t u, const std::array<std::uint32_t, 3>& tri, glm::dvec3 bary) const {
    const auto at = [&](const auto& values) {
      return float(bary.x) * values[tri[0]] + float(bary.y) * values[tri[1]] + float(bary.z) * values[tri[2]];
    };
    const std::size_t n = prim_.positions_m.size();
    if (prim_.uv0.size() == n && glm::length(at(prim_.uv0) - prim_.uv0[u]) > limits_.max_uv_error) return false;
    if (prim_.uv1.size() == n && glm::length(at(prim_.uv1) - prim_.uv1[u]) > limits_.max_uv_error) return false;
    if (prim_.colors.size() == n && glm::length(at(prim_.colors) - prim_.colors[u]) > 4.0f * limits_.max_uv_error) return false;
    if (prim_.normals.size() == n) {
      const glm::vec3 normal = at(prim_.normals);
      const float length = glm::length(normal);
      if (!(length > 0.0f) || glm::dot(normal / length, glm::normalize(prim_.normals[u])) < limits_.min_normal_cos) return false;
    }
    return true;
  }

  void drop_triangle_from(std::uint32_t v, std::uint32_t t) {
    auto& list = vertex_tris_[v];
    const auto it = std::find(list.begin(), list.end(), t);
    if (it == list.end()) return;
    *it = list.back();
    list.pop_back();
  }

  void collapse(std::uint32_t u, std::uint32_t v) {
    for (const std::uint32_t t : vertex_tris_[u]) {
      auto& tri = tris_[t];
      if (tri[0] == v || tri[1] == v || tri[2] == v) {
        tri_alive_[t] = 0;
        for (const std::uint32_t w : tri)
          if (w != u) drop_triangle_from(w, t);
        continue;
      }
      for (std::uint32_t& w : tri)
        if (w == u) w = v;
      vertex_tris_[v].push_back(t);
    }
    vertex_tris_[u].clear();
    quadrics_[v].add(quadrics_[u]);
    neighbours(v, changed_);
    changed_.push_back(v);
    for (const std::uint32_t w : changed_) {
      ++stamp_[w];
      push_candidate(w);
    }
  }

  const Primitive& prim_;
  SimplifyLimits limits_;
  FourInfluences influences_;
  std::vector<std::array<std::uint32_t, 3>> tris_;
  std::vector<char> tri_alive_;
  std::vector<std::vector<std::uint32_t>> vertex_tris_;
  std::vector<char> locked_;
  std::vector<std::uint32_t> stamp_;
  std::vector<Quadric> quadrics_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> heap_;
  std::vector<std::uint32_t> around_u_, around_v_, changed_;
  std::vector<std::pair<double, std::uint32_t>> choices_;
};

}  // namespace

std::vector<std::uint32_t> simplified_indices(const Primitive& prim, const SimplifyLimits& limits) {
  std::vector<std::uint32_t> indices = prim.indices;
  if (indices.empty())
    for (std::uint32_t v = 0; v < prim.positions_m.size(); ++v) indices.push_back(v);
  indices.resize(indices.size() / 3 * 3);
  if (prim.mode != PrimitiveMode::triangles || !prim.morph_targets.empty() || indices.empty()) return indices;
  return Simplifier(prim, indices, limits).run();
}

}  // namespace mesen::avatar
