#!/usr/bin/env python3
"""rover_sim --sensors-out: the scan files, read with the reader of docs/simulator.md (Sensors), hold what
the <lidar> elements describe, and every range on flat ground is the ray-plane distance.

usage: python3 test/sim/scan_file_test.py PATH/TO/rover_sim   (ctest: sensors_scan_file)
"""

import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
ROVER_SIM = None  # set from argv

# two lidars: a 2D one tilted 20 deg down (it sees the ground all around), a small 3D one with noise
WORLD = """<world name="scans" duration="1" seed="3">
  <rover urdf="{urdf}"/>
  <ground/>
  <sensors>
    <lidar name="tilted" xyz="0 0 0.5" rpy_deg="0 20 0" beams="72" rate_hz="20" range_min="0.1"/>
    <lidar name="cloud" channels="8" beams="64" elevation_min_deg="-40" elevation_max_deg="10" rate_hz="5"
           noise="0.05"/>
  </sensors>
  <mission><wait duration="5"/></mission>
</world>
"""


def doc_reader():
    """The Python block of docs/simulator.md's Sensors section, run: its read_scans and ray_direction."""
    with open(os.path.join(REPO, "docs", "simulator.md")) as f:
        text = f.read()
    section = text[text.index("## Sensors"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    namespace = {}
    exec(compile(block, "docs/simulator.md", "exec"), namespace)
    return namespace["read_scans"], namespace["ray_direction"]


class ScanFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        world = os.path.join(cls.tmp.name, "scans.world")
        with open(world, "w") as f:
            f.write(WORLD.format(urdf=os.path.join(REPO, "urdf", "rover.urdf")))
        cls.out = os.path.join(cls.tmp.name, "out")
        run = subprocess.run([ROVER_SIM, "--quiet", "--world", world, "--sensors-out", cls.out, "--summary",
                              os.devnull], capture_output=True, text=True)
        if run.returncode != 0:
            raise AssertionError(run.stderr)
        read_scans, ray_direction = doc_reader()
        cls.read_scans, cls.ray_direction = staticmethod(read_scans), staticmethod(ray_direction)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_one_file_per_lidar_with_its_header_and_a_record_per_scan(self):
        self.assertEqual(sorted(os.listdir(self.out)), ["cloud.scan", "tilted.scan"])
        header, scans = self.read_scans(os.path.join(self.out, "tilted.scan"))
        self.assertEqual((header["channels"], header["beams"]), (1, 72))
        self.assertAlmostEqual(header["azimuth_min"], -math.pi)
        self.assertAlmostEqual(header["range_min"], 0.1)
        self.assertAlmostEqual(header["range_max"], 30.0)
        # 20 Hz over 1 s from t = 0: 21 scans, 0.05 s apart
        self.assertEqual([round(s[0], 9) for s in scans], [round(0.05 * k, 9) for k in range(21)])
        header, scans = self.read_scans(os.path.join(self.out, "cloud.scan"))
        self.assertEqual((header["channels"], header["beams"]), (8, 64))
        self.assertEqual(len(scans), 6)
        self.assertAlmostEqual(header["elevation_min"], math.radians(-40))

    def test_ranges_on_flat_ground_are_the_ray_plane_distance(self):
        header, scans = self.read_scans(os.path.join(self.out, "tilted.scan"))
        for time, origin, rotation, ranges in scans:
            for i, r in enumerate(ranges):
                d = self.ray_direction(header, i)
                dz = sum(rotation[2][k] * d[k] for k in range(3))  # world z of the ray
                want = -origin[2] / dz if dz < 0 else math.inf
                if not header["range_min"] <= want <= header["range_max"]:
                    want = math.inf
                if math.isinf(want):
                    self.assertTrue(math.isinf(r), (time, i, r))
                else:  # float32 ranges: 6e-8 relative
                    self.assertAlmostEqual(r, want, delta=1e-6 * max(1.0, want), msg=(time, i))
        # the mount: pitched 20 deg down, so the beam straight ahead (azimuth 0: beam 36 of 72 over 360 deg)
        # meets the ground at height / sin 20 deg, and the beams pointing backwards see nothing
        _, origin, _, ranges = scans[-1]
        self.assertAlmostEqual(ranges[36], origin[2] / math.sin(math.radians(20)), delta=0.05)
        self.assertTrue(all(math.isinf(r) for r in ranges[:10] + ranges[-10:]))

    def test_noisy_returns_scatter_about_the_ground(self):
        header, scans = self.read_scans(os.path.join(self.out, "cloud.scan"))
        errors = []
        for _, origin, rotation, ranges in scans:
            for i, r in enumerate(ranges):
                d = self.ray_direction(header, i)
                dz = sum(rotation[2][k] * d[k] for k in range(3))
                want = -origin[2] / dz if dz < 0 else math.inf
                if header["range_min"] <= want <= header["range_max"]:
                    errors.append(r - want)
                else:
                    self.assertTrue(math.isinf(r))
        self.assertGreater(len(errors), 1000)
        sigma = math.sqrt(sum(e * e for e in errors) / len(errors))
        self.assertLess(abs(sigma - 0.05), 4 * 0.05 / math.sqrt(2 * len(errors)))


if __name__ == "__main__":
    ROVER_SIM = sys.argv.pop(1)
    unittest.main()
