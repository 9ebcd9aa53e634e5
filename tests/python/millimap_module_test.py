"""The millimap Python module against the command line and a Recording's own files.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at the module and MILLIMAP_BINARY and
MILLIMAP_SOURCE_DIR set. One simulated run (a generated office floor, 2 s, RadarHD's radar and
lidar configs) serves every test.
"""

import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import millimap

BINARY = os.environ["MILLIMAP_BINARY"]
SOURCE = os.environ["MILLIMAP_SOURCE_DIR"]
RADAR = os.path.join(SOURCE, "configs/radar/radarhd.yaml")
LIDAR = os.path.join(SOURCE, "configs/lidar/radarhd.yaml")


def run_millimap(*args):
    result = subprocess.run([BINARY, "-q", *args], capture_output=True, text=True)
    return result


def check_millimap(*args):
    result = run_millimap(*args)
    if result.returncode != 0:
        raise AssertionError(f"millimap {' '.join(args)}: exit {result.returncode}\n"
                             f"{result.stdout}{result.stderr}")
    return result.stdout


def index_rows(path):
    with open(path) as f:
        return [line.split() for line in f if line.strip()]


class MillimapModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix="millimap_python_")
        cls.scene = os.path.join(cls.root, "scene", "floor_0.yaml")
        cls.run_dir = os.path.join(cls.root, "run")
        check_millimap("scene", "generate", "--style", "office", "--floors", "1", "--seed", "3",
                       "--out", os.path.join(cls.root, "scene"))
        check_millimap("simulate", "--scene", cls.scene, "--radar", RADAR, "--lidar", LIDAR,
                       "--duration", "2", "--seed", "1", "--threads", "2", "--out", cls.run_dir)
        cls.recording = millimap.Recording(cls.run_dir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root)

    def test_arrays_agree_with_radar_stats(self):
        stats = json.loads(check_millimap("radar", "stats", "--run", self.run_dir, "--no-truth",
                                          "--json"))
        frames = self.recording.radar_frames()
        scans = self.recording.lidar_scans()
        self.assertEqual(len(frames), stats["radar_frames"])
        self.assertEqual(len(scans), stats["lidar_scans"])
        counts = np.array([len(f) for f in frames], dtype=float)
        self.assertGreater(counts.sum(), 0)
        self.assertEqual(np.count_nonzero(counts), stats["frames_with_points"])
        self.assertAlmostEqual(np.median(counts), stats["points_per_frame_median"], places=9)
        ghosts = [np.mean(f["is_ghost"]) for f in frames if len(f)]
        geometric = [np.mean(f["ghost_geometric"]) for f in frames if len(f)]
        self.assertAlmostEqual(np.median(ghosts), stats["ghost_fraction_median"], places=9)
        self.assertAlmostEqual(max(ghosts), stats["ghost_fraction_max"], places=9)
        self.assertAlmostEqual(np.median(geometric), stats["geometric_ghost_fraction_median"],
                               places=9)
        ratio = np.mean([len(s) for s in scans]) / counts.mean()
        self.assertAlmostEqual(ratio, stats["lidar_radar_point_ratio"], places=6)

    def test_arrays_agree_with_the_recordings_files(self):
        rec = self.recording
        header = rec.header
        self.assertEqual(header["format"], "millimap-recording")
        self.assertIs(header["complete"], True)
        # YAML 1.2 booleans only: the pose column y stays a string.
        self.assertEqual(header["poses"]["truth"]["columns"],
                         ["t", "x", "y", "z", "qx", "qy", "qz", "qw"])
        radar = header["streams"]["radar"]
        frames = rec.radar_frames()
        self.assertEqual(radar["frames"], len(frames))
        # The structured array's fields are the header's, in its order.
        self.assertEqual(frames[0].dtype.names, tuple(f["name"] for f in radar["fields"]))
        index = index_rows(os.path.join(self.run_dir, "radar", "index.txt"))
        self.assertEqual(len(index), len(frames))
        np.testing.assert_array_equal(rec.times("radar"), [float(row[0]) for row in index])
        for i, frame in enumerate(frames):
            raw = np.fromfile(os.path.join(self.run_dir, "radar", f"{i:06d}.bin"), dtype="<f4")
            raw = raw.reshape(-1, len(radar["fields"]))
            self.assertEqual(len(frame), int(index[i][1]))
            for column, name in enumerate(frame.dtype.names):
                np.testing.assert_array_equal(frame[name].astype("f4"), raw[:, column],
                                              err_msg=f"radar frame {i}, field {name}")
        scans = rec.lidar_scans()
        raw = np.fromfile(os.path.join(self.run_dir, "lidar", "000000.bin"), dtype="<f4")
        raw = raw.reshape(-1, 5)
        for column, name in enumerate(("x", "y", "z", "intensity", "ring")):
            np.testing.assert_array_equal(scans[0][name].astype("f4"), raw[:, column])
        for which in ("truth", "odom"):
            np.testing.assert_allclose(rec.poses(which),
                                       np.loadtxt(os.path.join(self.run_dir, f"poses_{which}.txt")),
                                       rtol=0, atol=1e-9)
        images = rec.radar_images()
        info = header["streams"]["radar_images"]
        self.assertEqual(images.shape, (info["frames"], info["rows"], info["columns"]))
        self.assertEqual(images.shape[1:], (256, 64))
        self.assertEqual(images.max(), 255)  # min-max normalised

    def test_an_imported_recording_has_only_the_fields_it_measured(self):
        # A ROS 1 bag of a TI radar's clouds (x, y, z, velocity), made by the import tests' own
        # writer, imported as real data: no simulation labels, so none in the arrays.
        bags = os.path.join(self.root, "bags")
        os.makedirs(bags)
        subprocess.run(["/usr/bin/python3",
                        os.path.join(SOURCE, "tests/sim/recording/import/make_ros1_bags.py"),
                        bags], check=True, capture_output=True)
        imported = os.path.join(self.root, "imported")
        check_millimap("import", "bag", os.path.join(bags, "zero_stamps.bag"), "--out", imported)
        recording = millimap.Recording(imported)
        fields = [f["name"] for f in recording.header["streams"]["radar"]["fields"]]
        self.assertEqual(fields, ["x", "y", "z", "velocity"])
        frames = recording.radar_frames()
        self.assertEqual(len(frames), 40)
        for i in (0, 39):
            self.assertEqual(frames[i].dtype.names, tuple(fields))
            raw = np.fromfile(os.path.join(imported, "radar", f"{i:06d}.bin"), dtype="<f4")
            np.testing.assert_array_equal(
                np.stack([frames[i][name] for name in fields], axis=1), raw.reshape(-1, 4))
        self.assertEqual(recording.lidar_scans(), [])

    def test_profiles_agree_with_the_recordings_files(self):
        # A survey of the corridor scene (as tests/e2e/survey_cli_test.cpp): one stop per class
        # within reach, 0.2 s dwells.
        trajectory = os.path.join(self.root, "survey.yaml")
        with open(trajectory, "w") as f:
            f.write("mode: survey\nrobot:\n  start: [10.0, 1.0, 0.0]\n"
                    "survey:\n  dwell_s: 0.2\n  targets:\n    max_per_class: 1\n")
        survey = os.path.join(self.root, "survey")
        check_millimap("simulate", "--scene", os.path.join(SOURCE, "scenes/corridor.yaml"),
                       "--trajectory", trajectory, "--seed", "3", "--threads", "2",
                       "--out", survey)
        recording = millimap.Recording(survey)
        profiles = recording.profiles()
        index = index_rows(os.path.join(survey, "profiles", "index.txt"))
        self.assertEqual(len(index), 9)
        self.assertEqual(profiles["values"].shape, (9, int(index[0][1])))
        np.testing.assert_array_equal(profiles["time"], [float(row[0]) for row in index])
        self.assertEqual([millimap.semantic_classes[c] for c in profiles["label"]],
                         [row[2] for row in index])
        for i in range(len(index)):
            raw = np.fromfile(os.path.join(survey, "profiles", f"{i:06d}.bin"), dtype="<f4")
            np.testing.assert_array_equal(profiles["values"][i], raw)
        self.assertEqual(profiles["unit"], recording.header["streams"]["profiles"]["unit"])
        self.assertEqual(recording.radar_frames(), [])

    def test_frame_equals_radar_frame_command(self):
        # The radar's pose at the run's middle, rounded to what --pose takes.
        t, x, y, z, qx, qy, qz, qw = self.recording.poses("truth")[20]
        yaw_deg = round(math.degrees(2 * math.atan2(qz, qw)), 1)
        x, y = round(x, 3), round(y, 3)
        height = 0.3
        pcd = os.path.join(self.root, "frame.pcd")
        check_millimap("radar", "frame", "--scene", self.scene, "--radar", RADAR, "--pose",
                       f"{x},{y},{yaw_deg}", "--height", str(height), "--seed", "7",
                       "--out", pcd)
        with open(pcd) as f:
            lines = f.read().splitlines()
        fields = lines[2].split()[1:]
        body = lines[lines.index("DATA ascii") + 1:]
        expected = np.array([[float(v) for v in line.split()] for line in body]).reshape(
            -1, len(fields))

        scene = millimap.Scene.load(self.scene)
        simulator = millimap.RadarSimulator(scene, RADAR)
        frame = simulator.frame(millimap.planar_pose(x, y, math.radians(yaw_deg), height),
                                seed=7)
        points = frame["points"]
        self.assertGreater(len(points), 10)
        self.assertEqual(len(points), len(expected))
        self.assertEqual(tuple(fields), points.dtype.names)
        for column, name in enumerate(fields):
            np.testing.assert_allclose(points[name].astype(float), expected[:, column],
                                       rtol=1e-6, atol=1e-6, err_msg=name)
        self.assertEqual(frame["image"].shape, (256, 64))
        self.assertEqual(frame["image"].dtype, np.uint8)
        # Another seed, other thermal noise: not the same frame.
        other = simulator.frame(millimap.planar_pose(x, y, math.radians(yaw_deg), height), seed=8)
        self.assertFalse(np.array_equal(other["image"], frame["image"]))
        # Without range_azimuth_image in the config there is no image.
        plain = millimap.RadarSimulator(scene).frame(millimap.planar_pose(x, y, 0.0))
        self.assertIsNone(plain["image"])

    def test_bad_input_raises_the_command_lines_message(self):
        missing = os.path.join(self.root, "no_such_run")
        result = run_millimap("radar", "stats", "--run", missing, "--no-truth")
        self.assertEqual(result.returncode, 2)
        prefix = "millimap: error: "
        self.assertTrue(result.stderr.startswith(prefix), result.stderr)
        with self.assertRaises(millimap.InputError) as raised:
            millimap.Recording(missing)
        self.assertEqual(str(raised.exception), result.stderr[len(prefix):].strip())
        self.assertIn("no_such_run", str(raised.exception))
        self.assertIsInstance(raised.exception, ValueError)
        with self.assertRaises(millimap.InputError):
            millimap.Scene.load(os.path.join(self.root, "no_such_scene.yaml"))
        with self.assertRaises(millimap.InputError):
            self.recording.poses("gps")
        with self.assertRaises(millimap.InputError):
            millimap.Dataset(self.root)  # a folder, not a dataset
        scene = millimap.Scene.load(self.scene)
        with self.assertRaises(millimap.InputError):
            millimap.RadarSimulator(scene).frame(np.eye(3))

    def test_radarhd_dataset_pairs_are_the_recorded_images(self):
        out = os.path.join(self.root, "ds_radarhd")
        check_millimap("dataset", "--format", "radarhd", "--split", "test", "--runs", self.run_dir,
                       "--out", out)
        dataset = millimap.Dataset(out)
        self.assertEqual(dataset.layout, "RadarHD")
        scans = self.recording.times("lidar")
        self.assertEqual(len(dataset), len(scans))
        self.assertEqual(len(millimap.Dataset(out, split="train")), 0)
        image_times = self.recording.times("radar_images")
        images = self.recording.radar_images()
        for i in (0, len(dataset) // 2, -1):
            pair = dataset[i]
            _, trajectory, index = os.path.splitext(pair["row"]["file"])[0].split("_")
            nearest = int(np.argmin(np.abs(image_times - scans[int(index)])))
            np.testing.assert_array_equal(pair["input"], images[nearest])
            self.assertEqual(pair["target"].shape, (256, 512))
            self.assertIsNone(pair["truth"])
        with self.assertRaises(IndexError):
            dataset[len(dataset)]

    def test_pix2pixhd_dataset_pairs(self):
        out = os.path.join(self.root, "ds_pix2pix")
        check_millimap("dataset", "--runs", self.run_dir, "--out", out, "--augment", "1")
        dataset = millimap.Dataset(out)
        self.assertEqual(dataset.layout, "pix2pixHD")
        with open(os.path.join(out, "manifest.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertGreater(len(rows), 0)
        self.assertEqual(len(dataset), len(rows))
        self.assertEqual([r["file"] for r in dataset.manifest], [r["file"] for r in rows])
        pair = dataset[0]
        self.assertEqual(pair["input"].shape, (64, 64, 3))
        # R: the radar map (0 occupied, 254 free, 205 unknown); B: the radar's hits, only on
        # cells the radar observed, and on every occupied one.
        radar, hits = pair["input"][:, :, 0], pair["input"][:, :, 2]
        self.assertTrue(set(np.unique(radar)) <= {0, 205, 254})
        self.assertEqual(hits[radar == 205].max(initial=0), 0)
        self.assertTrue((hits[radar == 0] > 0).all())
        self.assertEqual(pair["target"].shape, (64, 64))
        self.assertEqual(pair["truth"].shape, (64, 64))


if __name__ == "__main__":
    unittest.main(verbosity=2)
