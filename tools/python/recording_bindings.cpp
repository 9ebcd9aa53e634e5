// millimap.Recording: a Recording directory (sim/recording/recording.h), simulated or imported,
// through RecordingReader: the same checks, and the same error messages, as the command line.

#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/error.h"
#include "sim/recording/recording_header.h"
#include "sim/recording/recording_reader.h"
#include "tools/python/bindings.h"
#include "tools/python/numpy_conversions.h"

namespace millimap::python {
namespace {

// RecordingReader has no public constructor; Python holds the reader Open gives.
struct Recording {
  RecordingReader reader;
};

template <typename Read>
py::list ReadAll(size_t count, Read read) {
  py::list list;
  for (size_t i = 0; i < count; ++i) list.append(read(i));
  return list;
}

py::array Times(const RecordingReader& reader, const std::string& stream) {
  std::vector<double> times;
  auto collect = [&](size_t count, auto time_of) {
    for (size_t i = 0; i < count; ++i) times.push_back(time_of(i));
  };
  if (stream == "radar") {
    collect(reader.num_radar_frames(), [&](size_t i) { return reader.radar_time(i); });
  } else if (stream == "lidar") {
    collect(reader.num_lidar_scans(), [&](size_t i) { return reader.lidar_time(i); });
  } else if (stream == "profiles") {
    collect(reader.num_profiles(), [&](size_t i) { return reader.profile_time(i); });
  } else if (stream == "radar_images") {
    collect(reader.num_radar_images(), [&](size_t i) { return reader.radar_image_time(i); });
  } else {
    ThrowInputError("stream", "'" + stream + "': expected radar, lidar, profiles or radar_images");
  }
  return py::array_t<double>(static_cast<py::ssize_t>(times.size()), times.data());
}

// The profiles as one array: every profile of a stream has the same bins (one radar config).
py::dict Profiles(const RecordingReader& reader) {
  const size_t n = reader.num_profiles();
  std::vector<RangeProfile> profiles;
  for (size_t i = 0; i < n; ++i) profiles.push_back(reader.ReadProfile(i));
  const size_t bins = profiles.empty() ? 0 : profiles[0].bins.size();
  py::array_t<double> time(static_cast<py::ssize_t>(n));
  py::array_t<float> values({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(bins)});
  py::array_t<uint8_t> label(static_cast<py::ssize_t>(n));
  for (size_t i = 0; i < n; ++i) {
    RequireInput(profiles[i].bins.size() == bins, reader.FramePath(kProfilesDir, i),
                 std::to_string(profiles[i].bins.size()) + " bins, where profile 0 has " +
                     std::to_string(bins));
    time.mutable_at(i) = profiles[i].time;
    std::copy(profiles[i].bins.begin(), profiles[i].bins.end(), values.mutable_data(i, 0));
    label.mutable_at(i) = static_cast<uint8_t>(profiles[i].label);
  }
  py::dict out;
  out["time"] = time;
  out["values"] = values;
  out["label"] = label;
  out["unit"] = reader.header().profiles.unit;
  out["bin_size_m"] = reader.header().profiles.bin_size_m;
  return out;
}

py::array RadarImages(const RecordingReader& reader) {
  const StreamInfo& info = reader.header().radar_images;
  const size_t n = reader.num_radar_images();
  py::array_t<uint8_t> images(
      {static_cast<py::ssize_t>(n), py::ssize_t{info.rows}, py::ssize_t{info.columns}});
  for (size_t i = 0; i < n; ++i) {
    const RadarImage image = reader.ReadRadarImage(i);
    std::copy(image.pixels.begin(), image.pixels.end(), images.mutable_data(i, 0, 0));
  }
  return std::move(images);
}

}  // namespace

void BindRecording(py::module_& module) {
  py::class_<Recording>(module, "Recording", R"(A Recording directory, simulated or imported.

Recording(path, allow_incomplete=False) checks the header, every index and both pose files, as
the command line does; frames are read when asked for. An interrupted run (complete: false) is
refused unless allow_incomplete. Bad files raise millimap.InputError naming the file.)")
      .def(py::init([](const std::filesystem::path& path, bool allow_incomplete) {
             return Recording{
                 RecordingReader::Open(path.string(), AllowIncomplete(allow_incomplete))};
           }),
           py::arg("path"), py::arg("allow_incomplete") = false)
      .def_property_readonly(
          "path", [](const Recording& r) { return r.reader.directory(); }, "The directory.")
      .def_property_readonly(
          "header",
          [](const Recording& r) {
            return YamlToPython(YAML::Load(HeaderToYaml(r.reader.header())));
          },
          "recording.yaml as a dict: format, complete, scene, seed, smoke, poses, streams.")
      .def(
          "poses",
          [](const Recording& r, const std::string& which) {
            RequireInput(which == "truth" || which == "odom", "poses",
                         "'" + which + "': expected truth or odom");
            return PosesArray(which == "truth" ? r.reader.truth_poses() : r.reader.odom_poses());
          },
          py::arg("which") = "truth",
          "The body's poses, N x 8: time, x, y, z, qx, qy, qz, qw (poses_truth.txt or "
          "poses_odom.txt).")
      .def(
          "imu", [](const Recording& r) { return ImuArray(r.reader.imu_samples()); },
          "The IMU samples, N x 7: time, wx, wy, wz, ax, ay, az (empty without an IMU).")
      .def(
          "times",
          [](const Recording& r, const std::string& stream) { return Times(r.reader, stream); },
          py::arg("stream"),
          "Frame times of a stream (radar, lidar, profiles, radar_images), s, from its index.")
      .def(
          "radar_frames",
          [](const Recording& r) {
            return ReadAll(r.reader.num_radar_frames(), [&](size_t i) {
              return HeaderFields(RadarPointsArray(r.reader.ReadRadar(i).points),
                                  r.reader.header().radar.fields);
            });
          },
          "Every radar frame, a structured array of points in the radar frame with the fields "
          "the header lists: x, y, z, velocity, snr_db, and in simulated runs the labels "
          "is_ghost, bounces, element, class, ghost_geometric.")
      .def(
          "lidar_scans",
          [](const Recording& r) {
            return ReadAll(r.reader.num_lidar_scans(), [&](size_t i) {
              return HeaderFields(LidarPointsArray(r.reader.ReadLidar(i).points),
                                  r.reader.header().lidar.fields);
            });
          },
          "Every lidar scan, a structured array of points in the lidar frame with the fields the "
          "header lists: x, y, z, intensity, ring.")
      .def(
          "profiles", [](const Recording& r) { return Profiles(r.reader); },
          "The range profiles: dict of time (N), values (N x bins, float32), label (N, the "
          "class index of millimap.semantic_classes), unit and bin_size_m.")
      .def(
          "radar_images", [](const Recording& r) { return RadarImages(r.reader); },
          "RadarHD's range-azimuth images, N x rows x columns, uint8.")
      .def("__repr__", [](const Recording& r) {
        return "<millimap.Recording '" + r.reader.directory() + "': " + r.reader.ExtentText() + ">";
      });
}

}  // namespace millimap::python
