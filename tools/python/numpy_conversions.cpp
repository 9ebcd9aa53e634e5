#include "tools/python/numpy_conversions.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "sim/core/error.h"

namespace millimap::python {

// The records of the two point streams, laid out for numpy (PYBIND11_NUMPY_DTYPE).
struct RadarPointRecord {
  float x, y, z, velocity, snr_db;
  bool is_ghost;
  int32_t bounces;
  uint32_t element;
  uint8_t semantic_class;
  bool ghost_geometric;
};

struct LidarPointRecord {
  float x, y, z, intensity;
  int32_t ring;
};

void RegisterRecordTypes() {
  PYBIND11_NUMPY_DTYPE_EX(RadarPointRecord, x, "x", y, "y", z, "z", velocity, "velocity", snr_db,
                          "snr_db", is_ghost, "is_ghost", bounces, "bounces", element, "element",
                          semantic_class, "class", ghost_geometric, "ghost_geometric");
  PYBIND11_NUMPY_DTYPE(LidarPointRecord, x, y, z, intensity, ring);
}

py::array RadarPointsArray(const std::vector<RadarPoint>& points) {
  py::array_t<RadarPointRecord> array(static_cast<py::ssize_t>(points.size()));
  RadarPointRecord* out = array.mutable_data();
  for (size_t i = 0; i < points.size(); ++i) {
    const RadarPoint& p = points[i];
    out[i] = {p.x,
              p.y,
              p.z,
              p.velocity,
              p.snr_db,
              p.is_ghost,
              p.bounces,
              p.element,
              static_cast<uint8_t>(p.semantic_class),
              p.is_geometric_ghost};
  }
  return std::move(array);
}

py::array LidarPointsArray(const std::vector<LidarPoint>& points) {
  py::array_t<LidarPointRecord> array(static_cast<py::ssize_t>(points.size()));
  LidarPointRecord* out = array.mutable_data();
  for (size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    out[i] = {p.x, p.y, p.z, p.intensity, p.ring};
  }
  return std::move(array);
}

py::array HeaderFields(const py::array& records, const std::vector<FieldSpec>& fields) {
  const py::tuple known = records.dtype().attr("names");
  py::list names;
  for (const FieldSpec& f : fields) {
    for (const py::handle name : known) {
      if (name.cast<std::string>() == f.name) names.append(name);
    }
  }
  if (names.size() == known.size()) return records;
  // A copy laid out without the gaps the left-out fields would leave.
  return py::module_::import("numpy.lib.recfunctions")
      .attr("repack_fields")(records[names])
      .cast<py::array>();
}

namespace {

// items.size() x N float64, row i = row_of(items[i]).
template <size_t N, typename T, typename RowOf>
py::array TableArray(const std::vector<T>& items, RowOf row_of) {
  py::array_t<double> array({static_cast<py::ssize_t>(items.size()), py::ssize_t{N}});
  auto out = array.mutable_unchecked<2>();
  for (size_t i = 0; i < items.size(); ++i) {
    const std::array<double, N> row = row_of(items[i]);
    for (size_t c = 0; c < N; ++c) out(i, c) = row[c];
  }
  return std::move(array);
}

}  // namespace

py::array PosesArray(const std::vector<PoseStamped>& poses) {
  return TableArray<8>(poses, [](const PoseStamped& p) {
    return std::array<double, 8>{p.t, p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
  });
}

py::array ImuArray(const std::vector<ImuSample>& samples) {
  return TableArray<7>(samples, [](const ImuSample& s) {
    return std::array<double, 7>{s.t, s.wx, s.wy, s.wz, s.ax, s.ay, s.az};
  });
}

py::array ImageArray(const cv::Mat& image) {
  RequireInput(image.type() == CV_8UC1 || image.type() == CV_8UC3, "image",
               "expected an 8-bit grey or colour image");
  const py::ssize_t rows = image.rows, columns = image.cols;
  if (image.type() == CV_8UC1) {
    py::array_t<uint8_t> array({rows, columns});
    for (int r = 0; r < image.rows; ++r) {
      std::memcpy(array.mutable_data(r, 0), image.ptr<uint8_t>(r), image.cols);
    }
    return std::move(array);
  }
  py::array_t<uint8_t> array({rows, columns, py::ssize_t{3}});
  auto out = array.mutable_unchecked<3>();
  for (int r = 0; r < image.rows; ++r) {
    const cv::Vec3b* row = image.ptr<cv::Vec3b>(r);
    for (int c = 0; c < image.cols; ++c) {
      for (int k = 0; k < 3; ++k) out(r, c, k) = row[c][2 - k];  // B, G, R -> R, G, B
    }
  }
  return std::move(array);
}

py::array ImageArray(const RadarImage& image) {
  py::array_t<uint8_t> array({py::ssize_t{image.rows}, py::ssize_t{image.columns}});
  if (!image.pixels.empty()) {
    std::memcpy(array.mutable_data(), image.pixels.data(), image.pixels.size());
  }
  return std::move(array);
}

py::object YamlToPython(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return py::none();
  if (node.IsSequence()) {
    py::list list;
    for (const YAML::Node& item : node) list.append(YamlToPython(item));
    return std::move(list);
  }
  if (node.IsMap()) {
    py::dict dict;
    for (const auto& item : node) {
      dict[py::str(item.first.as<std::string>())] = YamlToPython(item.second);
    }
    return std::move(dict);
  }
  // A quoted scalar ("1") stays a string; plain ones become the narrowest type that reads them.
  // Booleans are YAML 1.2's core schema (true, false and their capitalised forms): yaml-cpp's
  // bool also reads y, n, yes, no, on and off, which would turn a column named y into True.
  if (node.Tag() != "!") {
    long long integer;
    if (YAML::convert<long long>::decode(node, integer)) return py::int_(integer);
    double number;
    if (YAML::convert<double>::decode(node, number)) return py::float_(number);
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return py::bool_(true);
    if (text == "false" || text == "False" || text == "FALSE") return py::bool_(false);
  }
  return py::str(node.Scalar());
}

Eigen::Isometry3d PoseFromArray(const py::array_t<double>& pose, const char* where) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  if (pose.ndim() == 2 && pose.shape(0) == 4 && pose.shape(1) == 4) {
    auto m = pose.unchecked<2>();
    Eigen::Matrix3d rotation;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rotation(r, c) = m(r, c);
      out.translation()(r) = m(r, 3);
    }
    RequireInput((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                     rotation.determinant() > 0,
                 where, "the 4 x 4 pose's rotation is not a rotation (orthonormal, det +1)");
    out.linear() = rotation;
    return out;
  }
  RequireInput(pose.ndim() == 1 && pose.shape(0) == 7, where,
               "expected a 4 x 4 matrix or x, y, z, qx, qy, qz, qw");
  auto v = pose.unchecked<1>();
  const Eigen::Quaterniond q(v(6), v(3), v(4), v(5));
  RequireInput(std::abs(q.norm() - 1) < 1e-6, where, "the quaternion is not of unit length");
  out.translation() = Eigen::Vector3d(v(0), v(1), v(2));
  out.linear() = q.toRotationMatrix();
  return out;
}

}  // namespace millimap::python
