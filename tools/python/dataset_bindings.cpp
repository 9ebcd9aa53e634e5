// millimap.Dataset: a training set that `millimap dataset` wrote, in either layout
// (mapping/dataset/dataset_layout.h), as numpy pairs with their manifest rows.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_layout.h"
#include "mapping/dataset/manifest.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "tools/python/bindings.h"
#include "tools/python/numpy_conversions.h"

namespace millimap::python {
namespace {

struct Dataset {
  std::string dir;
  mapping::DatasetLayout layout;
  std::vector<mapping::ManifestRow> rows;  // of the chosen split, in manifest order
};

Dataset OpenDataset(const std::string& dir, const std::string& split) {
  RequireInput(split.empty() || split == "train" || split == "test", "split",
               "'" + split + "': expected train, test or None");
  Dataset dataset{dir, mapping::DetectDatasetLayout(dir), {}};
  for (mapping::ManifestRow& row :
       mapping::ReadManifest((std::filesystem::path(dir) / mapping::kManifestFile).string())) {
    if (split.empty() || row.split == split) dataset.rows.push_back(std::move(row));
  }
  return dataset;
}

py::dict RowDict(const mapping::ManifestRow& row) {
  py::dict d;
  d["scene"] = row.scene;
  d["floor"] = row.floor;
  d["pose_x"] = row.pose_x;
  d["pose_y"] = row.pose_y;
  d["pose_yaw"] = row.pose_yaw;
  d["smoke"] = row.smoke;
  d["seed"] = row.seed;
  d["split"] = row.split;
  d["file"] = row.file;
  return d;
}

py::dict Pair(const Dataset& dataset, py::ssize_t i) {
  const py::ssize_t n = static_cast<py::ssize_t>(dataset.rows.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n)
    throw py::index_error("pair " + std::to_string(i) + " of " + std::to_string(n));
  const mapping::ManifestRow& row = dataset.rows[i];
  const mapping::PairImagePaths paths = mapping::PairImages(dataset.dir, dataset.layout, row);
  py::dict pair;
  pair["input"] = ImageArray(ReadImage(paths.input));
  pair["target"] = ImageArray(ReadImage(paths.target));
  pair["truth"] =
      paths.truth.empty() ? py::object(py::none()) : py::object(ImageArray(ReadImage(paths.truth)));
  pair["row"] = RowDict(row);
  return pair;
}

}  // namespace

void BindDataset(py::module_& module) {
  py::class_<Dataset>(module, "Dataset", R"(A training set written by `millimap dataset`.

Dataset(path, split=None): the pix2pixHD layout (input RGB: R radar map, G trajectory, B radar
hits; target: the lidar map; truth: the floor plan's map) or RadarHD's (input: the range-azimuth
image; target: the lidar label), told apart by its folders. dataset[i] is a dict of input, target,
truth (None in RadarHD's layout) as uint8 arrays and row, the manifest row; split='train' or
'test' keeps that split's pairs.)")
      .def(py::init([](const std::filesystem::path& path, const std::optional<std::string>& split) {
             return OpenDataset(path.string(), split.value_or(""));
           }),
           py::arg("path"), py::arg("split") = py::none())
      .def_property_readonly("path", [](const Dataset& d) { return d.dir; })
      .def_property_readonly("layout",
                             [](const Dataset& d) { return std::string(ToString(d.layout)); })
      .def_property_readonly(
          "manifest",
          [](const Dataset& d) {
            py::list rows;
            for (const mapping::ManifestRow& row : d.rows) rows.append(RowDict(row));
            return rows;
          },
          "The manifest rows of the pairs, as dicts (mapping/dataset/manifest.h).")
      .def("__len__", [](const Dataset& d) { return d.rows.size(); })
      .def("__getitem__", &Pair, py::arg("i"))
      .def("__repr__", [](const Dataset& d) {
        return "<millimap.Dataset '" + d.dir + "': " + ToString(d.layout) + ", " +
               std::to_string(d.rows.size()) + " pairs>";
      });
}

}  // namespace millimap::python
