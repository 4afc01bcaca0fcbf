// Naive surface nets on a regular grid, with each vertex pulled onto the surface afterwards.
#include "surface_nets.hpp"

#include <array>
#include <cmath>

namespace mesen::assets {

glm::vec3 gradient(const DistanceFn& distance, glm::vec3 p, float step_m) {
  const glm::vec3 dx{step_m, 0.0F, 0.0F}, dy{0.0F, step_m, 0.0F}, dz{0.0F, 0.0F, step_m};
  return glm::vec3(distance(p + dx) - distance(p - dx), distance(p + dy) - distance(p - dy),
                   distance(p + dz) - distance(p - dz)) /
         (2.0F * step_m);
}

TriangleSoup surface_nets(const DistanceFn& distance, const GridBox& box) {
  const glm::vec3 size_m = box.hi_m - box.lo_m;
  const int nx = static_cast<int>(std::ceil(size_m.x / box.cell_m));
  const int ny = static_cast<int>(std::ceil(size_m.y / box.cell_m));
  const int nz = static_cast<int>(std::ceil(size_m.z / box.cell_m));
  // Samples on grid points 0..n along each axis; cells 0..n−1.
  auto point_index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * (ny + 1) + j) * (nx + 1) + i; };
  auto cell_index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny + j) * nx + i; };
  auto point_m = [&](int i, int j, int k) { return box.lo_m + glm::vec3(i, j, k) * box.cell_m; };

  std::vector<float> value(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) value[point_index(i, j, k)] = distance(point_m(i, j, k));

  TriangleSoup soup;
  std::vector<int> cell_vertex(static_cast<std::size_t>(nx) * ny * nz, -1);
  static constexpr std::array<std::array<int, 6>, 12> kEdges{{
      {0, 0, 0, 1, 0, 0}, {0, 1, 0, 1, 1, 0}, {0, 0, 1, 1, 0, 1}, {0, 1, 1, 1, 1, 1},
      {0, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 1, 1}, {1, 0, 1, 1, 1, 1},
      {0, 0, 0, 0, 0, 1}, {1, 0, 0, 1, 0, 1}, {0, 1, 0, 0, 1, 1}, {1, 1, 0, 1, 1, 1},
  }};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        glm::vec3 sum{0.0F};
        int crossings = 0;
        for (const auto& e : kEdges) {
          const float a = value[point_index(i + e[0], j + e[1], k + e[2])];
          const float b = value[point_index(i + e[3], j + e[4], k + e[5])];
          if ((a < 0.0F) == (b < 0.0F)) continue;
          const float t = a / (a - b);
          sum += glm::mix(point_m(i + e[0], j + e[1], k + e[2]), point_m(i + e[3], j + e[4], k + e[5]), t);
          ++crossings;
        }
        if (crossings == 0) continue;
        cell_vertex[cell_index(i, j, k)] = static_cast<int>(soup.positions_m.size());
        soup.positions_m.push_back(sum / static_cast<float>(crossings));
      }

  // Pull each vertex onto the surface (two Newton steps along the gradient), but not out of its
  // neighbourhood, so thin features do not fold.
  const float step_m = 0.25F * box.cell_m;
  for (glm::vec3& p : soup.positions_m) {
    const glm::vec3 start = p;
    for (int it = 0; it < 2; ++it) {
      const glm::vec3 g = gradient(distance, p, step_m);
      const float g2 = glm::dot(g, g);
      if (g2 < 1e-8F) break;
      p -= distance(p) * g / g2;
    }
    const glm::vec3 moved = p - start;
    const float limit_m = 0.6F * box.cell_m;
    if (glm::length(moved) > limit_m) p = start + moved * (limit_m / glm::length(moved));
  }
  soup.normals.reserve(soup.positions_m.size());
  for (const glm::vec3& p : soup.positions_m) {
    const glm::vec3 g = gradient(distance, p, step_m);
    const float len = glm::length(g);
    soup.normals.push_back(len > 0.0F ? g / len : glm::vec3(0.0F, 1.0F, 0.0F));
  }

  // One quad per crossed grid edge, joining the four cells round it. The cell order below goes
  // counter-clockwise about the edge's +axis, so the quad faces +axis when the edge's low end is
  // inside.
  auto emit = [&](std::array<int, 4> c, bool low_inside) {
    if (!low_inside) std::swap(c[1], c[3]);
    const auto& P = soup.positions_m;
    const float d02 = glm::length(P[c[0]] - P[c[2]]);
    const float d13 = glm::length(P[c[1]] - P[c[3]]);
    auto tri = [&](int a, int b, int d) {
      soup.indices.push_back(static_cast<std::uint32_t>(a));
      soup.indices.push_back(static_cast<std::uint32_t>(b));
      soup.indices.push_back(static_cast<std::uint32_t>(d));
    };
    if (d02 <= d13) {
      tri(c[0], c[1], c[2]);
      tri(c[0], c[2], c[3]);
    } else {
      tri(c[0], c[1], c[3]);
      tri(c[1], c[2], c[3]);
    }
  };
  auto cv = [&](int i, int j, int k) { return cell_vertex[cell_index(i, j, k)]; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool inside = value[point_index(i, j, k)] < 0.0F;
        if (i < nx && j >= 1 && k >= 1 && j < ny && k < nz && inside != (value[point_index(i + 1, j, k)] < 0.0F))
          emit({cv(i, j - 1, k - 1), cv(i, j, k - 1), cv(i, j, k), cv(i, j - 1, k)}, inside);
        if (j < ny && i >= 1 && k >= 1 && i < nx && k < nz && inside != (value[point_index(i, j + 1, k)] < 0.0F))
          emit({cv(i - 1, j, k - 1), cv(i - 1, j, k), cv(i, j, k), cv(i, j, k - 1)}, inside);
        if (k < nz && i >= 1 && j >= 1 && i < nx && j < ny && inside != (value[point_index(i, j, k + 1)] < 0.0F))
          emit({cv(i - 1, j - 1, k), cv(i, j - 1, k), cv(i, j, k), cv(i - 1, j, k)}, inside);
      }
  return soup;
}

}  // namespace mesen::assets
