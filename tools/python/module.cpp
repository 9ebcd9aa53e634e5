// The `millimap` Python module: the project's libraries for those who train models in Python.
//   millimap.Recording       a Recording directory, simulated or real (recording_bindings.cpp)
//   millimap.Scene           a scene in Embree                      (simulator_bindings.cpp)
//   millimap.RadarSimulator  one radar frame at a pose, in memory   (simulator_bindings.cpp)
//   millimap.Dataset         a pix2pixHD or RadarHD training set    (dataset_bindings.cpp)
//   millimap.planar_pose, bundled_config, semantic_classes, set_verbosity
// Errors are millimap.InputError (a ValueError: bad input, the command line's exit 2) and
// millimap.IoError (an OSError: exit 74), with the message the command line prints.

#include <pybind11/pybind11.h>

#include <string>

#include "mapping/occupancy_grid.h"
#include "millimap_version.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/semantic_class.h"
#include "tools/config/config_paths.h"
#include "tools/python/bindings.h"
#include "tools/python/numpy_conversions.h"

namespace millimap::python {
namespace {

Verbosity ParseVerbosity(const std::string& text) {
  if (text == "quiet") return Verbosity::kQuiet;
  if (text == "normal") return Verbosity::kNormal;
  if (text == "verbose") return Verbosity::kVerbose;
  ThrowInputError("verbosity", "'" + text + "': expected quiet, normal or verbose");
}

}  // namespace
}  // namespace millimap::python

PYBIND11_MODULE(millimap, module) {
  namespace py = pybind11;
  using namespace millimap;
  module.doc() = "millimap: mmWave radar simulation and indoor-mapping testbed";
  module.attr("__version__") = MILLIMAP_VERSION;
  py::register_exception<InputError>(module, "InputError", PyExc_ValueError);
  py::register_exception<IoError>(module, "IoError", PyExc_OSError);

  python::RegisterRecordTypes();
  py::list classes;
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    classes.append(ToString(static_cast<SemanticClass>(c)));
  }
  module.attr("semantic_classes") = classes;

  module.def(
      "planar_pose",
      [](double x, double y, double yaw, double z) {
        const Eigen::Matrix4d matrix = mapping::PlanarPose(x, y, yaw, z).matrix();
        py::array_t<double> out({4, 4});
        for (int r = 0; r < 4; ++r) {
          for (int c = 0; c < 4; ++c) out.mutable_at(r, c) = matrix(r, c);
        }
        return out;
      },
      py::arg("x"), py::arg("y"), py::arg("yaw"), py::arg("z") = 0.3,
      "The 4 x 4 pose of a sensor at (x, y, z) m heading `yaw` rad about +z (REP-103); z "
      "defaults to `millimap radar frame --height`.");
  module.def("bundled_config", &config::BundledConfig, py::arg("relative"),
             "The path of a bundled config, e.g. bundled_config('radar/radarhd.yaml').");
  module.def(
      "set_verbosity",
      [](const std::string& level) { ConfigureLogging(python::ParseVerbosity(level)); },
      py::arg("level"), "The log level: quiet (warnings only), normal or verbose.");

  python::BindRecording(module);
  python::BindSimulator(module);
  python::BindDataset(module);
}
