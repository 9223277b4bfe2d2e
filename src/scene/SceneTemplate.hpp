#pragma once
// A scene file read once: shared meshes built, every number kept as a fixed value or a
// distribution. draw(seed, cloud) makes the Scene of one cloud - a pure function of
// (file, seed, cloud) - together with its sensor pose and the values it drew.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "trellis/scene/Param.hpp"
#include "trellis/scene/Scene.hpp"

namespace trellis {

struct DrawnScene {
  Scene scene;
  Pose sensorPose = Pose::Identity();
  std::vector<DrawnValue> values;  // every random value drawn, in draw order
  // Instance ids of the objects marked `ambiguous: true`, ascending: scored apart (scenes/README.md,
  // "Labels"), so a segmenter's figures can be given with and without them.
  std::vector<std::uint32_t> ambiguousInstances;
};

// World bounding boxes, in this cloud, of the objects drawn so far that have a `name`.
using NamedBounds = std::map<std::string, Eigen::AlignedBox3d>;

// What an object's draw may look at besides its own stream.
struct DrawState {
  const Pose* sensorPose = nullptr;  // set for objects drawn after the sensor
  const NamedBounds* named = nullptr;
};

class ObjectTemplate {
 public:
  virtual ~ObjectTemplate() = default;
  virtual void draw(Scene& scene, Drawer& drawer, const DrawState& state) const = 0;
  // Whether any draw differs from another (distributions or counts as ranges).
  virtual bool random() const = 0;
  // Objects that keep clear of the sensor (parallelepipeds pushed off it) are drawn after it.
  virtual bool afterSensor() const { return false; }
  // The key under which drawn values are recorded, e.g. "objects[2]".
  std::string label;
  std::string name;  // `name:` in the file; others place themselves around it or keep out of it
  bool ambiguous = false;  // `ambiguous: true` in the file: its instances are listed per cloud
  // Names this object refers to (around, keep_out), each with "FILE:LINE" of the reference.
  std::vector<std::pair<std::string, std::string>> references;
};

// Turns the base pose of the sensor (or of the robot carrying it) into the sensor pose and adds
// what rides along (the robot's meshes). The URDF mount implements it.
class SensorMount {
 public:
  virtual ~SensorMount() = default;
  virtual Pose mount(Scene& scene, const Pose& base, Drawer& drawer) const = 0;
  virtual bool random() const = 0;
};

class SceneTemplate {
 public:
  std::string name;
  std::string file;
  // The other files it read (meshes, a URDF and its meshes), as resolved, sorted, each once.
  std::vector<std::string> inputFiles;
  std::vector<std::unique_ptr<ObjectTemplate>> objects;  // the ground first, when there is one
  SensorPlacement placement;
  std::unique_ptr<SensorMount> mount;  // empty: the sensor is placed directly

  // `recordValues` off skips the bookkeeping strings in tight loops; `placeSensor` off leaves the
  // sensor pose (and the robot) out, for looking at the geometry alone.
  DrawnScene draw(std::uint64_t seed, std::uint64_t cloud, bool recordValues = true,
                  bool placeSensor = true) const;
  // True when every draw yields the same geometry (only the sensor pose changes per cloud).
  bool isStatic() const;
};

// YAML of the drawn values, one "name: value" line each (for manifests and `trellis scene export`).
std::string formatDrawnValues(const std::vector<DrawnValue>& values);

}  // namespace trellis
