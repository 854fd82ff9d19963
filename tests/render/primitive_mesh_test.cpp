// Tessellated primitives: closed, outward, and on the true surface.
#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <vector>

#include "render/primitive_mesh.h"


namespace {

// Every undirected edge used by exactly two triangles, once in each direction: closed and consistently wound.
bool closedAndConsistent(const render::TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  // positions may be duplicated (seams, flat faces): weld by position first
  std::vector<std::uint32_t> weld(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    weld[i] = static_cast<std::uint32_t>(i);
    for (size_t j = 0; j < i; ++j)
      if ((m.positions[i] - m.positions[j]).norm() < 1e-6f) {
        weld[i] = weld[j];
        break;
      }
  }
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++directed[{weld[m.indices[t + e]], weld[m.indices[t + (e + 1) % 3]]}];
  for (const auto& [edge, n] : directed) {
    if (n != 1) return false;
    auto back = directed.find({edge.second, edge.first});
    if (back == directed.end() || back->second != 1) return false;
  }
  return true;
}

// Every triangle's normal points away from the origin (all these shapes are convex around it).
bool outward(const render::TriangleMesh& m) {
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3f a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                          c = m.positions[m.indices[t + 2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0f) <= 0.0f) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a capsule mesh is one smooth closed surface at its radius from the axis segment", "[render]") {
  const double r = 0.2, len = 1.6;
  const render::TriangleMesh m = render::capsuleMesh(r, len, {24, 6});
  CHECK(closedAndConsistent(m));
  CHECK(outward(m));
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3d p = m.positions[i].cast<double>();
    const Eigen::Vector3d axis_point(0, 0, std::clamp(p.z(), -len / 2, len / 2));
    CHECK((p - axis_point).norm() == Approx(r).epsilon(1e-5));
    // smooth: the normal is the direction from the axis, so no crease where the caps meet the side
    CHECK((p - axis_point).normalized().isApprox(m.normals[i].cast<double>(), 1e-5));
  }
  double top = -1, bottom = 1;
  for (const Eigen::Vector3f& p : m.positions) {
    top = std::max(top, static_cast<double>(p.z()));
    bottom = std::min(bottom, static_cast<double>(p.z()));
  }
  CHECK(top == Approx(len / 2 + r));
  CHECK(bottom == Approx(-len / 2 - r));
}

TEST_CASE("box, sphere and cylinder meshes are closed, wound outwards and of the requested size", "[render]") {
  const render::TriangleMesh box = render::boxMesh({0.2, 1.3, 0.1});
  CHECK(box.triangleCount() == 12);
  CHECK(closedAndConsistent(box));
  CHECK(outward(box));
  for (const Eigen::Vector3f& p : box.positions)
    CHECK(p.cwiseAbs().isApprox(Eigen::Vector3f(0.1f, 0.65f, 0.05f)));
  const render::TriangleMesh sphere = render::sphereMesh(0.5, {16, 4});
  CHECK(closedAndConsistent(sphere));
  CHECK(outward(sphere));
  for (const Eigen::Vector3f& p : sphere.positions) CHECK(p.norm() == Approx(0.5f));
  const render::TriangleMesh cyl = render::cylinderMesh(0.3, 2.0, {16, 4});
  CHECK(closedAndConsistent(cyl));
  CHECK(outward(cyl));
}

TEST_CASE("primitive meshes carry texture coordinates: a box's faces each the whole image upright, round shapes "
          "wrapped once around from bottom to top", "[render]") {
  const render::TriangleMesh box = render::boxMesh({0.2, 1.3, 0.1});
  REQUIRE(box.uvs.size() == box.positions.size());
  for (size_t i = 0; i < box.positions.size(); ++i) {
    const Eigen::Vector3f& p = box.positions[i];
    const Eigen::Vector3f& n = box.normals[i];
    const Eigen::Vector2f& uv = box.uvs[i];
    CHECK((uv.x() == 0.0f || uv.x() == 1.0f));  // a face's corners are the image's
    CHECK((uv.y() == 0.0f || uv.y() == 1.0f));
    if (std::abs(n.z()) < 0.5f)
      CHECK((uv.y() == 1.0f) == (p.z() > 0.0f));  // the sides: the image's top at the box's top
    else
      CHECK((uv.y() == 1.0f) == (p.y() > 0.0f));  // the top and bottom: its top towards +y
  }
  // seen from outside, the image's right is to the viewer's right: on the +x face (seen from +x, right is +y)
  for (size_t i = 0; i < box.positions.size(); ++i)
    if (box.normals[i].x() > 0.5f) CHECK((box.uvs[i].x() == 1.0f) == (box.positions[i].y() > 0.0f));
  // round surfaces: v grows with z from 0 at the bottom to 1 at the top (a cylinder's flat caps aside)
  const std::vector<std::pair<render::TriangleMesh, bool>> round = {{render::cylinderMesh(0.3, 2.0, {16, 4}), true},
                                                                    {render::sphereMesh(0.5, {16, 4}), false},
                                                                    {render::capsuleMesh(0.2, 1.6), false}};
  for (const auto& [m, flat_caps] : round) {
    REQUIRE(m.uvs.size() == m.positions.size());
    std::vector<std::pair<float, float>> z_v;
    for (size_t i = 0; i < m.positions.size(); ++i) {
      CHECK(m.uvs[i].minCoeff() >= 0.0f);
      CHECK(m.uvs[i].maxCoeff() <= 1.0f);
      if (!flat_caps || std::abs(m.normals[i].z()) < 0.5f) z_v.emplace_back(m.positions[i].z(), m.uvs[i].y());
    }
    std::sort(z_v.begin(), z_v.end());
    CHECK(z_v.front().second == Approx(0.0f));
    CHECK(z_v.back().second == Approx(1.0f));
    for (size_t k = 1; k < z_v.size(); ++k) CHECK(z_v[k].second >= z_v[k - 1].second - 1e-6f);
  }
}
