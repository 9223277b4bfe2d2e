#include "trellis/scene/SceneTemplate.hpp"

#include <algorithm>
#include <sstream>

#include "trellis/core/Error.hpp"
#include "trellis/scene/SensorPlacement.hpp"

namespace trellis {

DrawnScene SceneTemplate::draw(std::uint64_t seed, std::uint64_t cloud, bool recordValues,
                               bool placeSensor) const {
  DrawnScene out;
  out.scene.name = name;
  out.scene.placement = placement;
  std::vector<DrawnValue>* record = recordValues ? &out.values : nullptr;
  NamedBounds named;
  auto drawObject = [&](std::size_t i, DrawState state) {
    // Object i owns the stream (seed, cloud, kSceneDraw, i + 1, copy): adding an object to a
    // file leaves every other object's draws as they were.
    Drawer drawer(seed, cloud, i + 1, 0, objects[i]->label, record);
    const std::size_t meshes = out.scene.meshes.size(), placed = out.scene.placed.size();
    const std::size_t members = out.scene.members.size();
    const std::uint32_t firstId = out.scene.nextInstance;
    state.named = &named;
    objects[i]->draw(out.scene, drawer, state);
    // Every builder hands out ids from nextInstance, so the object's own are those drawn now.
    if (objects[i]->ambiguous)
      for (std::uint32_t id = firstId; id < out.scene.nextInstance; ++id) out.ambiguousInstances.push_back(id);
    for (std::size_t k = members; k < out.scene.members.size(); ++k)
      out.scene.members[k].owner = static_cast<std::uint32_t>(i + 1);
    if (!objects[i]->name.empty()) named[objects[i]->name] = out.scene.bounds(meshes, placed);
  };
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (!objects[i]->afterSensor()) drawObject(i, {});
  // The sensor (or robot base) pose draws from kSensorPose as it always has, so scenes without
  // random objects keep the poses of earlier versions.
  DrawState after;
  if (placeSensor && !mount) out.sensorPose = sampleSensorPose(out.scene, seed, cloud);
  if (placeSensor && mount) {
    // The placement poses the robot's base; its lidar, up the URDF chain, must be clear of every
    // solid too, else base and joints are drawn again (from further streams, so still keyed).
    Drawer drawer(seed, cloud, 0, 0, "sensor", record);
    constexpr std::uint64_t kAttempts = 1000;
    for (std::uint64_t attempt = 0;; ++attempt) {
      const std::size_t meshes = out.scene.meshes.size(), placed = out.scene.placed.size();
      const std::size_t values = out.values.size();
      const std::uint32_t ids = out.scene.nextInstance;
      out.sensorPose = mount->mount(out.scene, sampleSensorPose(out.scene, seed, cloud, attempt), drawer);
      if (!out.scene.blocked(out.sensorPose.translation(), out.scene.placement.clearance)) break;
      if (attempt + 1 == kAttempts)
        throw Error("scene '" + name + "': the robot's lidar ended inside a solid in " + std::to_string(kAttempts) +
                    " draws; lower the clearance or move the lidar link");
      out.scene.meshes.resize(meshes);
      out.scene.placed.resize(placed);
      out.values.resize(values);
      out.scene.nextInstance = ids;
    }
  }
  if (placeSensor) after.sensorPose = &out.sensorPose;
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i]->afterSensor()) drawObject(i, after);
  std::sort(out.ambiguousInstances.begin(), out.ambiguousInstances.end());
  return out;
}

bool SceneTemplate::isStatic() const {
  for (const auto& object : objects)
    if (object->random() || object->afterSensor()) return false;
  // A robot's meshes ride on the base pose, which changes every cloud.
  return mount == nullptr;
}

std::string formatDrawnValues(const std::vector<DrawnValue>& values) {
  std::ostringstream out;
  out.precision(9);
  for (const auto& v : values) {
    out << "\"" << v.name << "\": ";
    if (v.text.empty()) out << v.number;
    else out << v.text;
    out << "\n";
  }
  return out.str();
}

}  // namespace trellis
