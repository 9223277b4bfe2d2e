#include "trellis/render/SceneRender.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "trellis/core/Error.hpp"
#include "trellis/picture/Legend.hpp"
#include "trellis/picture/PixelFont.hpp"
#include "trellis/scene/LatticeParts.hpp"

namespace trellis {

const Rgb kSky{214, 226, 238};

Rgb idColour(std::uint32_t id) {
  // The part ids in use (and the first instances) get colours far apart; the rest golden-angle hues.
  static const Rgb kFirst[16] = {{150, 150, 150}, {45, 160, 70},  {130, 60, 200}, {230, 190, 30}, {40, 170, 220},
                                 {140, 90, 50},   {190, 140, 90}, {70, 210, 100}, {235, 110, 30}, {20, 140, 140},
                                 {220, 60, 200},  {160, 200, 40}, {40, 90, 220},  {220, 40, 60},  {250, 120, 170},
                                 {100, 100, 240}};
  if (id < 16) return kFirst[id];
  // Hues a golden angle apart, so neighbouring ids differ; saturated, mid-bright.
  const double h = std::fmod(static_cast<double>(id) * 137.50776, 360.0) / 60.0;
  const double x = 1 - std::abs(std::fmod(h, 2.0) - 1);
  double r = 0, g = 0, b = 0;
  if (h < 1) r = 1, g = x;
  else if (h < 2) r = x, g = 1;
  else if (h < 3) g = 1, b = x;
  else if (h < 4) g = x, b = 1;
  else if (h < 5) r = x, b = 1;
  else r = 1, b = x;
  auto c = [](double v) { return static_cast<std::uint8_t>(40 + 190 * v); };
  return {c(r), c(g), c(b)};
}

namespace {

struct View {
  Vec3 eye, forward, right, up;
  double scale;  // image-plane metres per pixel at unit distance
  double cx, cy;

  explicit View(const Camera& c) {
    eye = c.eye;
    forward = (c.target - c.eye).normalized();
    right = forward.cross(c.up);
    if (right.norm() < 1e-9) throw Error("the camera's up must not point along its view");
    right.normalize();
    up = right.cross(forward);
    scale = 2 * std::tan(0.5 * c.fovDeg * M_PI / 180.0) / c.height;
    cx = 0.5 * c.width;
    cy = 0.5 * c.height;
  }
  Vec3 ray(double px, double py) const { return (forward + (px - cx) * scale * right - (py - cy) * scale * up).normalized(); }
  // Pixel of a world point; false behind the camera.
  bool project(const Vec3& p, double& px, double& py) const {
    const Vec3 d = p - eye;
    const double z = d.dot(forward);
    if (z < 1e-6) return false;
    px = cx + d.dot(right) / (z * scale);
    py = cy - d.dot(up) / (z * scale);
    return true;
  }
};

Rgb shade(Rgb c, double f) {
  auto s = [f](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(v * f, 0.0, 255.0)); };
  return {s(c.r), s(c.g), s(c.b)};
}

void line(RgbImage& image, double x0, double y0, double x1, double y1, Rgb c, int thickness) {
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int i = 0; i <= steps && steps < 100000; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    fillRect(image, x - thickness / 2, y - thickness / 2, x - thickness / 2 + thickness, y - thickness / 2 + thickness, c);
  }
}

std::string partName(std::uint32_t part) {
  static const std::map<std::uint32_t, std::string> extra = {{0, "none"}, {5, "trunk"}, {6, "branch"}, {7, "foliage"}};
  if (const auto e = extra.find(part); e != extra.end()) return "part " + std::to_string(part) + " " + e->second;
  for (const auto& r : partRoles())
    if (r.part == part) return "part " + std::to_string(part) + " " + r.word;
  return "part " + std::to_string(part);
}

}  // namespace

Camera frameObjects(const Scene& scene, std::uint32_t width, std::uint32_t height) {
  Eigen::AlignedBox3d box;
  for (const auto& mesh : scene.worldMeshes())
    if (mesh.surface.semantic != SemanticClass::kGround)
      for (const auto& v : mesh.vertices) box.extend(v.cast<double>());
  if (box.isEmpty()) box.extend(Vec3(-5, -5, 0)).extend(Vec3(5, 5, 2));
  Camera c;
  c.width = width;
  c.height = height;
  c.target = box.center();
  const double radius = std::max(0.5 * box.sizes().norm(), 1.0);
  const double distance = radius / std::sin(0.5 * c.fovDeg * M_PI / 180.0) * 1.05;
  c.eye = c.target + distance * Vec3(-0.55, -0.7, 0.45).normalized();
  return c;
}

RgbImage renderScene(const EmbreeScene& embree, const RenderOptions& options) {
  const Camera& cam = options.camera;
  if (cam.width < 16 || cam.height < 16 || cam.width > 8192 || cam.height > 8192)
    throw Error("a render must be 16..8192 pixels wide and high");
  const View view(cam);
  RgbImage image(cam.width, cam.height, kSky);
  std::map<std::uint32_t, std::pair<std::size_t, Rgb>> seen;  // legend key -> pixels, colour
  std::map<std::uint32_t, std::string> names;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      const Vec3 d = view.ray(px + 0.5, py + 0.5);
      RTCRayHit rh{};
      rh.ray = {static_cast<float>(view.eye.x()), static_cast<float>(view.eye.y()), static_cast<float>(view.eye.z()), 0,
                static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z()), 0,
                1e7f, 0xFFFFFFFFu, 0, 0};
      rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(embree.handle(), &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const Surface& s = embree.surface(rh.hit.instID[0], rh.hit.geomID);
      const Eigen::Vector3f n =
          embree.worldNormal(rh.hit.instID[0], Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z)).normalized();
      std::uint32_t key = 0;
      Rgb colour;
      switch (options.colour) {
        case RenderColour::kClass:
          key = static_cast<std::uint32_t>(s.semantic);
          colour = classColour(s.semantic);
          names[key] = className(s.semantic);
          break;
        case RenderColour::kInstance:
          key = s.instance;
          colour = s.semantic == SemanticClass::kGround ? classColour(s.semantic) : idColour(s.instance);
          names[key] = s.semantic == SemanticClass::kGround ? "ground" : "instance " + std::to_string(s.instance);
          break;
        case RenderColour::kPart:
          // The ground keeps its class colour, so the parts of the objects stand out on it.
          key = s.semantic == SemanticClass::kGround ? 0xFFFFFFFFu : s.part;
          colour = s.semantic == SemanticClass::kGround ? classColour(s.semantic) : idColour(s.part);
          names[key] = s.semantic == SemanticClass::kGround ? "ground" : partName(s.part);
          break;
      }
      // Head-on faces keep their colour; grazing ones darken towards a third of it.
      const double facing = std::abs(static_cast<double>(n.cast<double>().dot(d)));
      image.set(px, py, shade(colour, 0.35 + 0.65 * facing));
      auto& entry = seen[key];
      ++entry.first;
      entry.second = colour;
    }
  if (options.sensor) {
    const Vec3 o = options.sensor->translation();
    double x0, y0;
    if (view.project(o, x0, y0)) {
      const double axis = std::max(0.4, 0.06 * (o - view.eye).norm() * std::tan(0.5 * cam.fovDeg * M_PI / 180.0));
      const Rgb colours[3] = {{230, 30, 30}, {30, 190, 30}, {40, 70, 240}};
      for (int k = 0; k < 3; ++k) {
        double x1, y1;
        if (view.project(o + axis * options.sensor->linear().col(k), x1, y1)) line(image, x0, y0, x1, y1, colours[k], 3);
      }
      const int cx = static_cast<int>(std::lround(x0)), cy = static_cast<int>(std::lround(y0));
      fillRect(image, cx - 5, cy - 5, cx + 6, cy + 6, {20, 20, 20});
      fillRect(image, cx - 3, cy - 3, cx + 4, cy + 4, {255, 255, 255});
    }
  }
  if (options.legend && !seen.empty()) {
    // The largest entries first, at most 14, in a white box at the top left.
    std::vector<std::pair<std::size_t, std::uint32_t>> order;
    for (const auto& [key, e] : seen) order.emplace_back(e.first, key);
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    if (order.size() > 14) order.resize(14);
    std::vector<LegendEntry> rows;
    for (const auto& [count, key] : order) rows.push_back({seen[key].second, names[key]});
    if (options.sensor) rows.push_back({Rgb{255, 255, 255}, "sensor: x red y green z blue"});
    drawLegend(image, 8, 8, rows);
  }
  return image;
}

}  // namespace trellis
