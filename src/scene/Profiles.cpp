#include "trellis/scene/Profiles.hpp"

#include <array>
#include <cmath>

namespace trellis {

namespace {

using Point2 = Eigen::Vector2d;
using Loop = std::vector<Point2>;

// A section: boundary loops (outer counter-clockwise, holes clockwise, seen from +x) and a
// triangulation of the area between them (counter-clockwise), for the end caps.
struct Section {
  std::vector<Loop> loops;
  std::vector<std::array<Point2, 3>> cap;
};

void addRectangleCap(Section& s, double y0, double z0, double y1, double z1) {
  s.cap.push_back({Point2(y0, z0), Point2(y1, z0), Point2(y1, z1)});
  s.cap.push_back({Point2(y0, z0), Point2(y1, z1), Point2(y0, z1)});
}

Loop rectangle(double y0, double z0, double y1, double z1) {
  return {Point2(y0, z0), Point2(y1, z0), Point2(y1, z1), Point2(y0, z1)};
}

Loop reversed(Loop loop) { return Loop(loop.rbegin(), loop.rend()); }

// The ring between two counter-clockwise loops of equal size, point i facing point i.
void addRingCap(Section& s, const Loop& outer, const Loop& inner) {
  const std::size_t n = outer.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    s.cap.push_back({outer[i], outer[j], inner[j]});
    s.cap.push_back({outer[i], inner[j], inner[i]});
  }
}

Loop circle(double radius, int segments) {
  Loop loop;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    loop.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return loop;
}

Section section(const Profile& p) {
  Section s;
  const double w = 0.5 * p.width, d = 0.5 * p.depth;
  const double t = std::min({p.thickness, w, d});
  switch (p.kind) {
    case ProfileKind::kBox:
    case ProfileKind::kFlatBar:
      s.loops.push_back(rectangle(-w, -d, w, d));
      addRectangleCap(s, -w, -d, w, d);
      break;
    case ProfileKind::kHollowBox: {
      const Loop outer = rectangle(-w, -d, w, d), inner = rectangle(-w + t, -d + t, w - t, d - t);
      s.loops = {outer, reversed(inner)};
      addRingCap(s, outer, inner);
      break;
    }
    case ProfileKind::kIBeam: {
      // Flanges along y at z = +-d, web along z at y = 0.
      const double h = 0.5 * t;
      s.loops.push_back({Point2(-w, -d), Point2(w, -d), Point2(w, -d + t), Point2(h, -d + t),
                         Point2(h, d - t), Point2(w, d - t), Point2(w, d), Point2(-w, d),
                         Point2(-w, d - t), Point2(-h, d - t), Point2(-h, -d + t), Point2(-w, -d + t)});
      addRectangleCap(s, -w, -d, w, -d + t);
      addRectangleCap(s, -h, -d + t, h, d - t);
      addRectangleCap(s, -w, d - t, w, d);
      break;
    }
    case ProfileKind::kLAngle:
      // Legs along +y and +z from the corner at (-w, -d): the envelope stays centred on the axis.
      s.loops.push_back({Point2(-w, -d), Point2(w, -d), Point2(w, -d + t), Point2(-w + t, -d + t),
                         Point2(-w + t, d), Point2(-w, d)});
      addRectangleCap(s, -w, -d, w, -d + t);
      addRectangleCap(s, -w, -d + t, -w + t, d);
      break;
    case ProfileKind::kRoundTube: {
      const Loop outer = circle(w, p.segments), inner = circle(w - t, p.segments);
      s.loops = {outer, reversed(inner)};
      addRingCap(s, outer, inner);
      break;
    }
    case ProfileKind::kRoundBar: {
      s.loops.push_back(circle(w, p.segments));
      for (int i = 1; i + 1 < p.segments; ++i)
        s.cap.push_back({s.loops[0][0], s.loops[0][static_cast<std::size_t>(i)],
                         s.loops[0][static_cast<std::size_t>(i + 1)]});
      break;
    }
  }
  return s;
}

}  // namespace

const std::vector<std::string>& profileNames() {
  static const std::vector<std::string> names = {"box", "hollow_box", "i_beam", "l_angle",
                                                 "flat_bar", "round_tube", "round_bar"};
  return names;
}

bool parseProfileName(const std::string& name, ProfileKind& out) {
  const auto& names = profileNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) {
      out = static_cast<ProfileKind>(i);
      return true;
    }
  return false;
}

TriangleMesh profileMesh(const Profile& profile, double length, const Pose& frame, const Surface& surface) {
  const Section s = section(profile);
  TriangleMesh mesh;
  mesh.surface = surface;
  auto vertex = [&](double x, const Point2& p) {
    mesh.vertices.push_back((frame * Vec3(x, p.x(), p.y())).cast<float>());
    return static_cast<int>(mesh.vertices.size() - 1);
  };
  // Walls: one quad per loop edge; its own four vertices keep every face flat-shaded.
  for (const Loop& loop : s.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Point2& a = loop[i];
      const Point2& b = loop[(i + 1) % loop.size()];
      const int a0 = vertex(0, a), b0 = vertex(0, b), b1 = vertex(length, b), a1 = vertex(length, a);
      mesh.triangles.emplace_back(a0, b0, b1);
      mesh.triangles.emplace_back(a0, b1, a1);
    }
  for (const auto& tri : s.cap) {
    const int p0 = vertex(0, tri[0]), p1 = vertex(0, tri[1]), p2 = vertex(0, tri[2]);
    mesh.triangles.emplace_back(p0, p2, p1);  // the x = 0 cap faces -x
    const int q0 = vertex(length, tri[0]), q1 = vertex(length, tri[1]), q2 = vertex(length, tri[2]);
    mesh.triangles.emplace_back(q0, q1, q2);
  }
  return mesh;
}

}  // namespace trellis
