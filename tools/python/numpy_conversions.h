#pragma once
// The project's types as numpy arrays and Python objects, for the bindings (module.cpp). Every
// array is a copy that Python owns.
//   radar points: structured, one field per RadarFields() entry (sim/recording/recording.h), in
//                 its order and with its names: x y z velocity snr_db (float32), is_ghost
//                 (bool), bounces (int32), element (uint32), class (uint8, SemanticClass),
//                 ghost_geometric (bool)
//   lidar points: structured, LidarFields(): x y z intensity (float32), ring (int32)
//   poses:        N x 8 float64, time x y z qx qy qz qw (the TUM rows of poses_*.txt)
//   images:       uint8, rows x columns (grey) or rows x columns x 3 (R, G, B)

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap::python {

namespace py = pybind11;

// Registers the point records' numpy types; once, before any array of points is made.
void RegisterRecordTypes();

py::array RadarPointsArray(const std::vector<RadarPoint>& points);
py::array LidarPointsArray(const std::vector<LidarPoint>& points);
// `records` with only the fields a stream's header lists, in its order (an importer of real
// data writes only what it measured: a missing field means "not measured", not its default).
// Names the record type lacks are left out.
py::array HeaderFields(const py::array& records, const std::vector<FieldSpec>& fields);
py::array PosesArray(const std::vector<PoseStamped>& poses);
py::array ImuArray(const std::vector<ImuSample>& samples);  // N x 7: t wx wy wz ax ay az
// A CV_8UC1 or CV_8UC3 (B, G, R) image; InputError for another type.
py::array ImageArray(const cv::Mat& image);
py::array ImageArray(const RadarImage& image);

// A YAML document as dicts, lists, and scalars (int, float, bool or str, in that order of
// preference; bools as YAML 1.2's core schema spells them, so "y" and "on" stay strings; null as
// None).
py::object YamlToPython(const YAML::Node& node);

// A sensor pose from a 4 x 4 homogeneous matrix or a 7-vector x y z qx qy qz qw; InputError
// naming `where` for any other shape or a matrix whose rotation is not orthonormal.
Eigen::Isometry3d PoseFromArray(const py::array_t<double>& pose, const char* where);

}  // namespace millimap::python
