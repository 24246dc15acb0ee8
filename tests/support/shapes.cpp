#include "tests/support/shapes.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

namespace suiboku::test {
namespace {

Mesh to_mesh(const std::vector<Eigen::Vector3f>& pts, const std::vector<Eigen::Vector3i>& tris) {
  RowMatrixX3f V(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = pts[i];
  RowMatrixX3i F(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = tris[i];
  return build_mesh(V, F, "test shape");
}

}  // namespace

Mesh make_icosphere(int levels, float radius) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Eigen::Vector3f> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& q : p) q.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((p[static_cast<std::size_t>(a)] + p[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(p.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  for (auto& q : p) q *= radius;
  return to_mesh(p, f);
}

Mesh make_torus(float R, float r, int nu, int nv) {
  std::vector<Eigen::Vector3f> p;
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const float u =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(nu);
      const float v =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(nv);
      p.emplace_back((R + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                     (R + r * std::cos(v)) * std::sin(u));
    }
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      // Outward orientation: (du × dv) points away from the tube centre for this parametrisation.
      f.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return to_mesh(p, f);
}

Mesh make_cube(float h, int n) {
  std::vector<Eigen::Vector3f> p;
  std::vector<Eigen::Vector3i> f;
  // Each face: origin corner and two in-plane axes chosen so (a × b) points outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = static_cast<float>(sign);
      Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
      a[(axis + 1) % 3] = 1.0f;
      b[(axis + 2) % 3] = 1.0f;
      if (a.cross(b).dot(normal) < 0.0f) std::swap(a, b);
      const int base = static_cast<int>(p.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          const float s = -h + 2.0f * h * static_cast<float>(i) / static_cast<float>(n);
          const float t = -h + 2.0f * h * static_cast<float>(j) / static_cast<float>(n);
          p.push_back(h * normal + s * a + t * b);
        }
      const auto id = [&](int i, int j) { return base + i * (n + 1) + j; };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
          f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
  return to_mesh(p, f);  // build_mesh welds the shared face borders
}

Mesh make_cylinder(float r, float h, int around, int along) {
  std::vector<Eigen::Vector3f> p;
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const float u =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(around);
      p.emplace_back(r * std::cos(u),
                     -0.5f * h + h * static_cast<float>(j) / static_cast<float>(along),
                     r * std::sin(u));
    }
  const auto id = [&](int i, int j) { return j * around + (i + around) % around; };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      f.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return to_mesh(p, f);
}

}  // namespace suiboku::test
