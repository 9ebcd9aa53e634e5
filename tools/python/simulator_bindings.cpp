// millimap.Scene and millimap.RadarSimulator: single radar frames at chosen poses, in memory
// (tools/config/radar_frame_setup.h, as `millimap radar frame` simulates them), so that a
// PyTorch Dataset can draw frames on the fly.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "tools/config/config_paths.h"
#include "tools/config/radar_frame_setup.h"
#include "tools/python/bindings.h"
#include "tools/python/numpy_conversions.h"

namespace millimap::python {

void BindSimulator(py::module_& module) {
  py::class_<config::TracedScene>(module, "Scene",
                                  "A scene's triangles in Embree, with its construction library.")
      .def_static(
          "load",
          [](const std::filesystem::path& path,
             const std::optional<std::filesystem::path>& constructions) {
            return config::TracedScene::Load(path.string(),
                                             constructions ? constructions->string() : "");
          },
          py::arg("path"), py::arg("constructions") = py::none(),
          "A floor plan, mesh scene or ROS map YAML, with the construction library at "
          "`constructions` (default: the bundled configs/constructions.yaml).")
      .def_property_readonly("path", [](const config::TracedScene& s) { return s.path; })
      .def_property_readonly(
          "triangles",
          [](const config::TracedScene& s) { return s.embree->mesh().num_triangles(); })
      .def("__repr__", [](const config::TracedScene& s) {
        return "<millimap.Scene '" + s.path +
               "': " + std::to_string(s.embree->mesh().num_triangles()) + " triangles>";
      });

  py::class_<config::FrameRadar>(module, "RadarSimulator", R"(The radar simulator over a Scene.

RadarSimulator(scene, radar=<bundled awr1443.yaml>, smoke='clear', threads=1): smoke is clear,
visibility=<m>, soot=<g/m^3> or a smoke YAML, as for `millimap radar frame --smoke`.)")
      .def(py::init([](const config::TracedScene& scene, const std::filesystem::path& radar,
                       const std::string& smoke, int threads) {
             return std::make_unique<config::FrameRadar>(scene, radar.string(), smoke, threads);
           }),
           py::arg("scene"), py::arg("radar") = config::BundledConfig("radar/awr1443.yaml"),
           py::arg("smoke") = "clear", py::arg("threads") = 1,
           py::keep_alive<1, 2>())  // the simulator keeps references into the scene
      .def(
          "frame",
          [](const config::FrameRadar& radar, const py::array_t<double>& pose, uint64_t seed,
             const std::array<double, 3>& velocity, double time) {
            const Eigen::Isometry3d world_T_sensor = PoseFromArray(pose, "pose");
            RadarDetections detections;
            {
              py::gil_scoped_release release;
              detections = radar.Simulate(world_T_sensor,
                                          Eigen::Vector3d(velocity[0], velocity[1], velocity[2]),
                                          seed, time);
            }
            py::dict out;
            out["points"] = RadarPointsArray(detections.points);
            out["image"] = detections.range_azimuth_image.pixels.empty()
                               ? py::object(py::none())
                               : py::object(ImageArray(detections.range_azimuth_image));
            return out;
          },
          py::arg("pose"), py::arg("seed") = 1,
          py::arg("velocity") = std::array<double, 3>{0, 0, 0}, py::arg("time") = 0.0,
          R"(One frame of the radar at `pose` (the sensor's pose in the scene: 4 x 4 matrix or
x, y, z, qx, qy, qz, qw; see millimap.planar_pose) moving at `velocity` (m/s, scene frame),
thermal noise from `seed`, smoke sampled at `time` (s). A dict: points (a structured array, as
Recording.radar_frames gives) and image (RadarHD's range-azimuth image, uint8 rows x columns,
when the radar config enables range_azimuth_image, else None). Nothing is written.)");
}

}  // namespace millimap::python
