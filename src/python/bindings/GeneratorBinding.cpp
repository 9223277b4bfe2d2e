// Clouds made in-process: the scene and sensor readers, the scanner and dataset/CloudFactory,
// exactly as `trellis generate` calls them, so cloud i equals OUT/clouds/NNNNNN.pcd.
#include <mutex>

#include <pcl/conversions.h>
#include <pybind11/stl.h>

#include "trellis/dataset/CloudFactory.hpp"
#include "trellis/io/PcdFile.hpp"
#include "trellis/python/Bindings.hpp"
#include "trellis/python/CloudArrays.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/sensor/ScanGeometryOf.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis::python {

namespace {

// One scene and sensor, read once; clouds made one at a time (the scanner itself is parallel).
class Generator {
 public:
  Generator(const std::string& scene, const std::string& sensor, std::uint64_t seed, const std::string& frame,
            const std::string& layout, const std::string& order)
      : options_(scanOptionsNamed(frame, layout, order, "")),
        scene_(loadSceneTemplate(scene)),
        scanner_(loadSensorFile(sensor)),
        // The grid in the points' frame, as segmenter/run's datasetScanGeometry reads it.
        scan_(scanGeometryOf(scanner_.spec(), options_.frame)),
        factory_(scene_, scanner_, options_, seed, 1) {}

  py::dict cloud(std::uint64_t index) {
    CloudParts parts;
    Pose pose;
    py::dict draws;
    std::vector<DrawRecord> drawn;
    std::vector<std::uint32_t> ambiguous;
    {
      py::gil_scoped_release released;
      CloudProduct product = make(index);
      pcl::PCLPointCloud2 raw;
      pcl::toPCLPointCloud2(product.cloud, raw);
      parts = cloudParts(std::move(raw), cloudStem(index));
      parts.labelled.scan = scan_;
      pose = product.sensorPose;
      drawn = std::move(product.draws);
      ambiguous = std::move(product.ambiguousInstances);
    }
    py::dict cloud = cloudDict(parts);
    cloud["pose"] = poseArray(pose);
    cloud["draws"] = drawsDict(drawn);
    cloud["ambiguous_instances"] = ambiguous;
    cloud["index"] = index;
    return cloud;
  }

  void write(std::uint64_t index, const std::string& path, const std::string& encodingName) {
    const PcdEncoding encoding = pcdEncodingNamed(encodingName, "encoding");
    py::gil_scoped_release released;
    writeCloud(path, make(index).cloud, encoding);
  }

  const std::string& sceneName() const { return scene_.name; }
  const std::string& sensorName() const { return scanner_.spec().name; }
  const ScanGeometry& scan() const { return scan_; }

 private:
  CloudProduct make(std::uint64_t index) {
    // One worker slot: calls from several Python threads take turns.
    const std::lock_guard<std::mutex> lock(mutex_);
    return factory_.make(index, 0);
  }

  ScanOptions options_;
  SceneTemplate scene_;
  Scanner scanner_;
  ScanGeometry scan_;
  CloudFactory factory_;
  std::mutex mutex_;
};

}  // namespace

void bindGenerator(py::module_& m) {
  py::class_<Generator>(m, "Generator", "Clouds of a scene and sensor file, made in-process")
      .def(py::init<const std::string&, const std::string&, std::uint64_t, const std::string&, const std::string&,
                    const std::string&>(),
           py::arg("scene"), py::arg("sensor"), py::arg("seed"), py::arg("frame"), py::arg("layout"),
           py::arg("order"), py::call_guard<py::gil_scoped_release>())
      .def("cloud", &Generator::cloud, py::arg("index"), "Cloud `index` as trellis.Cloud's keyword arguments")
      .def("write", &Generator::write, py::arg("index"), py::arg("path"), py::arg("encoding"),
           "Writes cloud `index` as `trellis generate` does (PCL's writer, atomically)")
      .def_property_readonly("scene_name", &Generator::sceneName)
      .def_property_readonly("sensor_name", &Generator::sensorName)
      .def_property_readonly("scan", &Generator::scan);
}

}  // namespace trellis::python
