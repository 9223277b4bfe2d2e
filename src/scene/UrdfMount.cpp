#include "trellis/scene/UrdfMount.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "trellis/core/Error.hpp"
#include "trellis/scene/Builders.hpp"
#include "trellis/scene/MeshFile.hpp"
#include "trellis/scene/Primitives.hpp"

namespace trellis {

namespace {

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  pose.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  pose.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return pose;
}

// One visual of a link, meshed in the link's frame.
struct Visual {
  std::string link;
  Pose origin = Pose::Identity();
  TriangleMesh mesh;  // for box, cylinder, sphere
  std::shared_ptr<const MeshGroup> file;
  Vec3 scale = Vec3::Ones();
  std::uint32_t part = 0;
};

class UrdfMount : public SensorMount {
 public:
  urdf::ModelInterfaceSharedPtr model;
  std::string baseLink, lidarLink;
  std::map<std::string, Param> joints;  // movable joints by name; unlisted ones stay at 0
  std::vector<Visual> visuals;
  float reflectivity = 0.3f;

  bool random() const override {
    for (const auto& [name, p] : joints)
      if (p.random()) return true;
    return false;
  }

  // The pose of `link` in the base link's frame, at the joint values `q`.
  Pose linkInBase(const std::string& link, const std::map<std::string, double>& q) const {
    Pose pose = Pose::Identity();
    for (auto l = model->getLink(link); l && l->name != baseLink; l = l->getParent()) {
      const auto& joint = l->parent_joint;
      if (!joint) throw Error("URDF: link '" + link + "' is not below '" + baseLink + "'");
      Pose motion = Pose::Identity();
      const auto value = q.find(joint->name);
      const double v = value == q.end() ? 0.0 : value->second;
      const Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS)
        motion.linear() = Eigen::AngleAxisd(v, axis.normalized()).matrix();
      else if (joint->type == urdf::Joint::PRISMATIC)
        motion.translation() = v * axis.normalized();
      pose = toPose(joint->parent_to_joint_origin_transform) * motion * pose;
    }
    return pose;
  }

  Pose mount(Scene& scene, const Pose& base, Drawer& drawer) const override {
    std::map<std::string, double> q;
    for (const auto& [name, p] : joints) q[name] = drawer(p, ("joints." + name).c_str());
    const std::uint32_t robot = scene.nextInstance++;
    std::map<std::string, Pose> linkPoses;
    for (const auto& v : visuals) {
      auto found = linkPoses.find(v.link);
      if (found == linkPoses.end()) found = linkPoses.emplace(v.link, base * linkInBase(v.link, q)).first;
      const Pose world = found->second * v.origin;
      if (v.file) {
        Eigen::Affine3d transform = Eigen::Affine3d(world.matrix());
        transform.scale(v.scale);
        scene.placed.push_back({v.file, transform, robot});
        continue;
      }
      TriangleMesh mesh = v.mesh;
      for (auto& p : mesh.vertices) p = (world * p.cast<double>()).cast<float>();
      mesh.surface.instance = robot;
      scene.meshes.push_back(std::move(mesh));
    }
    return base * linkInBase(lidarLink, q);
  }
};

// urdfdom reports why a file fails on stderr, several lines per failure; the first error is kept
// here instead, for the one-line error.
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  UrdfdomMessages() { console_bridge::useOutputHandler(this); }
  ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomMessages(const UrdfdomMessages&) = delete;
  UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || !firstError.empty()) return;
    firstError = text;
    for (char& c : firstError)
      if (c == '\n' || c == '\r') c = ' ';
  }
  std::string firstError;
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& path, std::string& reason) {
  // console_bridge's handler is process-wide.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  UrdfdomMessages messages;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  reason = messages.firstError;
  return model;
}

// urdfdom accepts joints whose links form a loop beside the tree (a -> b -> a); every walk up the
// tree would then never end. Names a link on such a loop, or "" when every link reaches the root.
std::string linkOnACycle(const urdf::ModelInterface& model) {
  for (const auto& [name, link] : model.links_) {
    std::size_t steps = 0;
    for (auto l = link; l; l = l->getParent())
      if (++steps > model.links_.size()) return name;
  }
  return "";
}

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const urdf::Pose& p) {
  return finite(p.position) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

// Whether `link` is `ancestor` or below it.
bool below(const urdf::LinkConstSharedPtr& link, const std::string& ancestor) {
  for (auto l = link; l; l = l->getParent())
    if (l->name == ancestor) return true;
  return false;
}

}  // namespace

std::unique_ptr<SensorMount> readUrdfMount(YamlMap& sensor, const YAML::Node& node, const ReadContext& context) {
  YamlMap map(node, sensor.file(), "'urdf'");
  map.expectOnly({"file", "base_link", "lidar_link", "joints", "reflectivity"});
  auto m = std::make_unique<UrdfMount>();
  const YAML::Node fileNode = map.requireChild("file");
  const std::string path = context.resolve(fileNode.Scalar());
  context.reads(path);
  if (!std::filesystem::exists(path))
    map.fail(fileNode, "URDF file '" + path + "' not found; paths are relative to the scene file's folder");
  if (std::filesystem::is_directory(path)) map.fail(fileNode, "URDF file '" + path + "' is a folder, not a file");
  std::string reason;
  m->model = parseUrdf(path, reason);
  if (!m->model)
    map.fail(fileNode, "'" + path + "' is not a valid URDF: " + (reason.empty() ? "urdfdom could not parse it" : reason));
  if (const std::string link = linkOnACycle(*m->model); !link.empty()) {
    // The loop's links own each other (shared_ptr children); cut them so that the model is freed.
    for (const auto& [name, l] : m->model->links_) l->child_links.clear();
    map.fail(fileNode, "'" + path + "': link '" + link + "' is on a loop of joints; a URDF must be a tree");
  }
  for (const auto& [name, joint] : m->model->joints_) {
    if (!finite(joint->parent_to_joint_origin_transform) || !finite(joint->axis))
      map.fail(fileNode, "'" + path + "': joint '" + name + "' has a non-finite origin or axis");
    const urdf::Vector3& a = joint->axis;
    if (joint->type != urdf::Joint::FIXED && joint->type != urdf::Joint::FLOATING &&
        joint->type != urdf::Joint::PLANAR && !(a.x * a.x + a.y * a.y + a.z * a.z > 1e-12))
      map.fail(fileNode, "'" + path + "': joint '" + name + "' has a zero axis; give its <axis xyz=\"...\"/> a direction");
  }
  std::vector<std::string> linkNames;
  for (const auto& [name, link] : m->model->links_) linkNames.push_back(name);
  auto linkKey = [&](const std::string& key, const std::string& fallback) {
    const YAML::Node n = map.child(key);
    const std::string name = n ? n.Scalar() : fallback;
    if (!m->model->getLink(name)) failUnknown(map, n ? n : node, "link", name, linkNames);
    return name;
  };
  m->baseLink = linkKey("base_link", m->model->getRoot()->name);
  m->lidarLink = linkKey("lidar_link", "lidar_link");
  if (!below(m->model->getLink(m->lidarLink), m->baseLink))
    map.fail(node, "link '" + m->lidarLink + "' is not below '" + m->baseLink + "' in the URDF; pick a base_link above it");
  m->reflectivity = readReflectivity(map, 0.3);
  if (const YAML::Node joints = map.child("joints")) {
    if (!joints.IsMap()) map.fail(joints, "'joints' must map joint names to values (rad or m) or distributions");
    std::vector<std::string> movable;
    for (const auto& [name, j] : m->model->joints_)
      if (j->type != urdf::Joint::FIXED) movable.push_back(name);
    for (const auto& entry : joints) {
      const std::string name = entry.first.Scalar();
      const auto joint = m->model->getJoint(name);
      if (!joint || joint->type == urdf::Joint::FIXED) failUnknown(map, entry.first, "movable joint", name, movable);
      const Param p = readParam(map, entry.second, name);
      if (joint->limits && joint->type != urdf::Joint::CONTINUOUS &&
          (p.lowest() < joint->limits->lower - 1e-9 || p.highest() > joint->limits->upper + 1e-9))
        map.fail(entry.second, "joint '" + name + "' must stay within its URDF limits [" +
                                   std::to_string(joint->limits->lower) + ", " + std::to_string(joint->limits->upper) + "]");
      m->joints[name] = p;
    }
  }
  // Visuals of every link below the base, except the lidar's own (its rays start inside them).
  std::uint32_t part = 0;
  CounterRng smooth(0, 0, RngPurpose::kSceneDraw);
  for (const auto& [name, link] : m->model->links_) {
    ++part;
    if (!below(link, m->baseLink) || below(link, m->lidarLink)) continue;
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      if (!finite(visual->origin)) map.fail(fileNode, "'" + path + "': a visual of link '" + name + "' has a non-finite origin");
      Visual v;
      v.link = name;
      v.origin = toPose(visual->origin);
      v.part = part;
      v.mesh.surface = {SemanticClass::kRobot, 0, m->reflectivity, part};
      const auto& g = *visual->geometry;
      if (g.type == urdf::Geometry::BOX) {
        const auto& box = static_cast<const urdf::Box&>(g);
        v.mesh = boxMesh(Pose::Identity(), Vec3(box.dim.x, box.dim.y, box.dim.z), v.mesh.surface);
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        addFrustum(v.mesh, Vec3(0, 0, -0.5 * c.length), Vec3(0, 0, 0.5 * c.length), c.radius, c.radius, 16);
      } else if (g.type == urdf::Geometry::SPHERE) {
        const auto& s = static_cast<const urdf::Sphere&>(g);
        addBlob(v.mesh, Vec3::Zero(), Vec3::Constant(s.radius), 0.0, smooth);
      } else if (g.type == urdf::Geometry::MESH) {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        std::string file = mesh.filename;
        for (const std::string prefix : {"file://", "package://"})
          if (file.rfind(prefix, 0) == 0) {
            file = file.substr(prefix.size());
            // package://pkg/path: resolved beside the URDF, as the package's own folder.
            if (prefix == "package://") file = file.substr(file.find('/') + 1);
          }
        if (file.empty()) map.fail(fileNode, "'" + path + "': a mesh of link '" + name + "' names no file");
        const std::filesystem::path resolved = std::filesystem::path(path).parent_path() / file;
        const std::string meshPath = file.front() == '/' ? file : resolved.string();
        context.reads(meshPath);
        try {
          v.file = loadMeshFile(meshPath, v.mesh.surface);
        } catch (const Error& e) {
          map.fail(fileNode, std::string(e.what()) + " (a visual of link '" + name + "')");
        }
        v.scale = Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      }
      m->visuals.push_back(std::move(v));
    }
  }
  map.finish();
  return m;
}

}  // namespace trellis
