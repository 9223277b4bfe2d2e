// `trellis scene render`'s picture: what is in front of the camera has its colour where it
// should be (class, instance or part), the sky behind, the sensor marked, a legend.
#include <gtest/gtest.h>

#include "trellis/render/SceneRender.hpp"
#include "trellis/scene/Builders.hpp"

namespace trellis {
namespace {

bool near(Rgb a, Rgb b, int tolerance = 2) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

std::string show(Rgb c) { return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b); }

struct Stage {
  Scene scene;
  std::uint32_t box = 0;
  RenderOptions options;
  Stage() {
    addGroundPlane(scene, {40, 40}, 0.0, 0.2f);
    box = addBox(scene, Pose(Eigen::Translation3d(0, 0, 1)), Vec3(2, 2, 2), SemanticClass::kParallelepiped, 0.5f);
    Profile bar;
    bar.width = bar.depth = 0.3;
    addMember(scene, Vec3(3, 0, 0.5), Vec3(3, 0, 2.5), bar, 0, {SemanticClass::kStructure, 0, 0.5f, 9});
    options.camera.eye = Vec3(0, -10, 1);
    options.camera.target = Vec3(0, 0, 1);
    options.camera.fovDeg = 40;
    options.camera.width = 320;
    options.camera.height = 240;
    options.legend = false;
  }
  Rgb at(const RgbImage& image, double x, double y) const {
    return image.get(static_cast<std::uint32_t>(x * image.width), static_cast<std::uint32_t>(y * image.height));
  }
};

TEST(SceneRender, ColoursByClassWhereTheObjectsAre) {
  Stage s;
  const EmbreeScene embree(s.scene);
  const RgbImage image = renderScene(embree, s.options);
  ASSERT_EQ(image.width, 320u);
  // The box's face looks straight at the camera: exactly the class colour, unshaded.
  EXPECT_TRUE(near(s.at(image, 0.5, 0.5), classColour(SemanticClass::kParallelepiped))) << show(s.at(image, 0.5, 0.5));
  // Sky above the horizon, ground below it (grazing, so darker: same hue, lower value).
  EXPECT_TRUE(near(s.at(image, 0.5, 0.02), kSky, 0));
  const Rgb ground = s.at(image, 0.5, 0.98), g = classColour(SemanticClass::kGround);
  EXPECT_LT(ground.r, g.r + 1);
  EXPECT_NEAR(static_cast<double>(ground.r) / ground.b, static_cast<double>(g.r) / g.b, 0.1) << show(ground);
  // The bar 3 m to the right is structure-coloured (seen 17 deg off its face: 3 % darker).
  bool structure = false;
  for (double x = 0.75; x < 0.95; x += 0.005)
    structure = structure || near(s.at(image, x, 0.5), classColour(SemanticClass::kStructure), 12);
  EXPECT_TRUE(structure);
}

TEST(SceneRender, InstanceAndPartColours) {
  Stage s;
  const EmbreeScene embree(s.scene);
  s.options.colour = RenderColour::kInstance;
  EXPECT_TRUE(near(s.at(renderScene(embree, s.options), 0.5, 0.5), idColour(s.box)));
  s.options.colour = RenderColour::kPart;
  const RgbImage parts = renderScene(embree, s.options);
  EXPECT_TRUE(near(s.at(parts, 0.5, 0.5), idColour(0))) << "a box has part 0";
  bool nine = false;
  for (double x = 0.75; x < 0.95; x += 0.005) nine = nine || near(s.at(parts, x, 0.5), idColour(9), 12);
  EXPECT_TRUE(nine) << "the bar's part 9";
}

TEST(SceneRender, MarksTheSensorAndDrawsALegend) {
  Stage s;
  const EmbreeScene embree(s.scene);
  const Pose sensor(Eigen::Translation3d(-2, -5, 1));
  s.options.sensor = &sensor;
  s.options.legend = true;
  const RgbImage image = renderScene(embree, s.options);
  // The marker's white centre sits where the sensor projects: 2 m left at 5 m depth.
  const double f = 0.5 * 240 / std::tan(20 * M_PI / 180);
  const double px = 160 - 2 / 5.0 * f;
  EXPECT_TRUE(near(image.get(static_cast<std::uint32_t>(px), 120), {255, 255, 255}, 0));
  // The legend's first swatch is the colour that fills most of the view.
  const Rgb swatch = image.get(8 + 12, 8 + 6 + 4);
  EXPECT_TRUE(near(swatch, classColour(SemanticClass::kGround), 0) || near(swatch, classColour(SemanticClass::kParallelepiped), 0))
      << show(swatch);
  EXPECT_TRUE(near(image.get(10, 10), {250, 250, 250}, 0)) << "the legend's box";
}

}  // namespace
}  // namespace trellis
