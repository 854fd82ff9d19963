#include "render/primitive_mesh.h"

#include <cmath>

#include "render/render_error.h"

namespace render {
namespace {

void addVertex(TriangleMesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector2d& uv) {
  m.positions.push_back(p.cast<float>());
  m.normals.push_back(n.normalized().cast<float>());
  m.uvs.push_back(uv.cast<float>());
}

void addTriangle(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// A surface of revolution about z from a profile of (radius, z, normal radial part, normal z part) points,
// ordered from the bottom to the top; `segments` copies around the axis, the seam duplicated. Texture coordinates
// wrap the image once around: u from 0 to 1 counter-clockwise seen from above (from x), v from 0 at the bottom to
// 1 at the top in proportion to the length along the profile.
void addRevolution(TriangleMesh& m, const std::vector<Eigen::Vector4d>& profile, int segments) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  std::vector<double> along(profile.size(), 0.0);
  for (size_t k = 1; k < profile.size(); ++k)
    along[k] = along[k - 1] + (profile[k].head<2>() - profile[k - 1].head<2>()).norm();
  const double total = along.back() > 0.0 ? along.back() : 1.0;
  for (int s = 0; s <= segments; ++s) {
    const double a = 2.0 * M_PI * (s % segments) / segments, c = std::cos(a), sn = std::sin(a);
    const double u = static_cast<double>(s) / segments;
    for (size_t k = 0; k < profile.size(); ++k) {
      const Eigen::Vector4d& pr = profile[k];
      addVertex(m, {pr[0] * c, pr[0] * sn, pr[1]}, {pr[2] * c, pr[2] * sn, pr[3]}, {u, along[k] / total});
    }
  }
  const auto rows = static_cast<std::uint32_t>(profile.size());
  for (int s = 0; s < segments; ++s)
    for (std::uint32_t k = 0; k + 1 < rows; ++k) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(s) * rows + k, b = a + rows;
      // skip the degenerate triangles at the poles (radius 0)
      if (profile[k][0] > 0.0) addTriangle(m, a, b, a + 1);
      if (profile[k + 1][0] > 0.0) addTriangle(m, a + 1, b, b + 1);
    }
}

// A flat disc at height z facing +z (up) or -z, the image's square fitted around it as seen from outside (its
// up along y).
void addDisc(TriangleMesh& m, double radius, double z, bool up, int segments) {
  const auto centre = static_cast<std::uint32_t>(m.positions.size());
  const Eigen::Vector3d n(0, 0, up ? 1 : -1);
  addVertex(m, {0, 0, z}, n, {0.5, 0.5});
  for (int s = 0; s < segments; ++s) {
    const double a = 2.0 * M_PI * s / segments, c = std::cos(a), sn = std::sin(a);
    addVertex(m, {radius * c, radius * sn, z}, n, {0.5 + (up ? 0.5 : -0.5) * c, 0.5 + 0.5 * sn});
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
    const std::uint32_t b = centre + 1 + static_cast<std::uint32_t>((s + 1) % segments);
    if (up)
      addTriangle(m, centre, a, b);
    else
      addTriangle(m, centre, b, a);
  }
}

// Quarter-circle profile points of a cap of `radius` centred at height zc, from the equator to the pole
// (top = true) or from the pole to the equator (top = false).
void addCapProfile(std::vector<Eigen::Vector4d>& profile, double radius, double zc, bool top, int rings) {
  for (int k = 0; k <= rings; ++k) {
    const int i = top ? k : rings - k;
    const double phi = 0.5 * M_PI * i / rings;  // 0 at the equator, pi/2 at the pole
    const double r = i == rings ? 0.0 : std::cos(phi), s = i == rings ? 1.0 : std::sin(phi), z = top ? s : -s;
    profile.emplace_back(radius * r, zc + radius * z, r, z);
  }
}

int checkedSegments(const TessellationDef& t) { return std::max(8, t.segments); }
int checkedRings(const TessellationDef& t) { return std::max(2, t.rings); }

}  // namespace

TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = size / 2.0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      // two in-face directions u, v with u x v = n
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      Eigen::Vector3d u = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
      u[ua] = h[ua];
      v[va] = h[va] * sign;
      const Eigen::Vector3d c = n.cwiseProduct(h);
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      // the whole image on the face, not mirrored seen from outside: upright (+z) on the sides, +y up on the top
      // and bottom; its right is up x n
      const int upa = axis == 2 ? 1 : 2, ra = 3 - axis - upa;
      const Eigen::Vector3d up = Eigen::Vector3d::Unit(upa), right = up.cross(n);
      const auto uv = [&](const Eigen::Vector3d& p) {
        const auto along = [](double x, double half) { return half > 0.0 ? 0.5 + 0.5 * x / half : 0.5; };
        return Eigen::Vector2d(along(p.dot(right), h[ra]), along(p.dot(up), h[upa]));
      };
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(c - u - v), Eigen::Vector3d(c + u - v),
                                       Eigen::Vector3d(c + u + v), Eigen::Vector3d(c - u + v)})
        addVertex(m, p, n, uv(p));
      addTriangle(m, base, base + 1, base + 2);
      addTriangle(m, base, base + 2, base + 3);
    }
  return m;
}

TriangleMesh sphereMesh(double radius, const TessellationDef& t) {
  TriangleMesh m;
  std::vector<Eigen::Vector4d> profile;
  addCapProfile(profile, radius, 0.0, false, checkedRings(t));
  profile.pop_back();  // the equator once
  addCapProfile(profile, radius, 0.0, true, checkedRings(t));
  addRevolution(m, profile, checkedSegments(t));
  return m;
}

TriangleMesh cylinderMesh(double radius, double length, const TessellationDef& t) {
  TriangleMesh m;
  const int segments = checkedSegments(t);
  addRevolution(m, {{radius, -length / 2, 1, 0}, {radius, length / 2, 1, 0}}, segments);
  addDisc(m, radius, length / 2, true, segments);
  addDisc(m, radius, -length / 2, false, segments);
  return m;
}

TriangleMesh capsuleMesh(double radius, double length, const TessellationDef& t) {
  TriangleMesh m;
  std::vector<Eigen::Vector4d> profile;
  addCapProfile(profile, radius, -length / 2, false, checkedRings(t));  // ends on the lower equator
  addCapProfile(profile, radius, length / 2, true, checkedRings(t));    // starts on the upper equator
  addRevolution(m, profile, checkedSegments(t));
  return m;
}

TriangleMesh primitiveMesh(const robot::Geometry& g, const TessellationDef& t) {
  switch (g.type) {
    case robot::GeometryType::Box: return boxMesh(g.box_size);
    case robot::GeometryType::Sphere: return sphereMesh(g.radius, t);
    case robot::GeometryType::Cylinder: return cylinderMesh(g.radius, g.length, t);
    case robot::GeometryType::Capsule: return capsuleMesh(g.radius, g.length, t);
    case robot::GeometryType::Mesh: break;
  }
  throw RenderError("primitiveMesh: expected a box, cylinder, sphere or capsule, got a mesh");
}

}  // namespace render
