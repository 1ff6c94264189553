"""Simulator.sensors (the world's <sensors>) and the loads of RoverState, against physics and the ground truth."""

import math
import os

import numpy as np
import pytest

import mobmanip

G = 9.81


def rover_urdf(name="rover.urdf"):
    for folder in mobmanip.data_directories():
        path = os.path.join(folder, "urdf", name)
        if os.path.isfile(path):
            return path
    pytest.fail("no urdf/%s in mobmanip.data_directories()" % name)


def world(tmp_path, sensors, extra="", seed=3):
    """A flat world with `sensors` inside <sensors> (and `extra` obstacles), written to tmp_path."""
    path = tmp_path / "sensors.world"
    path.write_text('<?xml version="1.0"?>\n<world name="sensors" duration="10" seed="%d">\n'
                    '  <physics dt="0.001" iterations="20"/>\n  <rover urdf="%s" position="0 0 0"/>\n'
                    '  <ground height="0"/>\n%s  <sensors>\n%s  </sensors>\n</world>\n'
                    % (seed, rover_urdf(), extra, sensors))
    return str(path)


def test_without_sensors_every_group_is_absent():
    r = mobmanip.Simulator("flat", controller=None).sensors
    for group in (r.imu_sample, r.encoder_sample, r.steer_sample, r.suspension_sample, r.arm_sample,
                  r.wheel_force_sample, r.force_torque_sample):
        assert not group.present and group.samples == 0 and math.isnan(group.time)
    assert r.lidars == [] and r.cameras == []


def test_noise_free_sensors_read_the_ground_truth_and_gravity(tmp_path):
    sim = mobmanip.Simulator(world(tmp_path, '    <imu rate_hz="200"/>\n    <encoders ticks_per_rev="4096"/>\n'
                                              '    <suspension/>\n    <arm_encoders/>\n    <wheel_forces/>\n'
                                              '    <force_torque joint="arm_5"/>\n'), controller=None)
    sim.step(3000)  # settled on its wheels
    r, s = sim.sensors, sim.state
    assert r.imu_sample.present and r.imu_sample.samples == 601  # t = 0, 5 ms, ..., 3 s
    assert r.imu_sample.time == pytest.approx(3.0, abs=1e-9)
    # at rest the specific force is +g along the body's up axis and nothing turns: on average, since the
    # body chatters on its soft contacts (+-0.5 m/s^2 from sample to sample, its speed below 1 cm/s)
    accel, gyro = [], []
    for _ in range(400):  # 2 s, one IMU sample per 5 ms
        sim.step(5)
        accel.append(sim.sensors.accel)
        gyro.append(sim.sensors.gyro)
    up = sim.state.rotation.T @ np.array([0.0, 0.0, G])
    np.testing.assert_allclose(np.mean(accel, axis=0), up, atol=0.02)
    np.testing.assert_allclose(np.mean(gyro, axis=0), 0.0, atol=1e-3)
    # encoders: the exact angle floored to a tick; joint sensors: the exact angles (sampled at 100 Hz)
    tick = 2 * math.pi / 4096
    assert np.all(np.abs(r.wheel_angle - s.wheel_angle) <= tick + 1e-9)
    np.testing.assert_array_equal(r.wheel_angle, r.wheel_ticks * tick)
    np.testing.assert_allclose(r.rocker, s.rocker, atol=1e-6)
    np.testing.assert_allclose(r.arm_q, s.arm_q, atol=1e-6)
    # Newton: the wheel load cells (base_link frame, level) carry the weight
    weight = sim.model.total_mass * G
    assert r.wheel_force.shape == (6, 3)
    assert r.wheel_force[:, 2].sum() == pytest.approx(weight, rel=0.02)
    assert s.wheel_normal_force.sum() == pytest.approx(weight, rel=0.02)
    # the wrist sensor reads what the state's joint reaction says
    loads = s.joint_loads
    assert r.force_torque_sample.present
    np.testing.assert_allclose(r.ft_force, loads["arm_5"]["force"], atol=1e-9)
    np.testing.assert_allclose(r.ft_torque, loads["arm_5"]["torque"], atol=1e-9)


def test_joint_loads_are_named_and_carry_the_rover(tmp_path):
    sim = mobmanip.Simulator("flat", controller=None)
    sim.step(3000)
    loads = sim.state.joint_loads
    for name in ("rocker_left", "rocker_right", "bogie_left", "bogie_right", "differential", "steer_1", "arm_1",
                 "arm_5"):
        assert name in loads, name
    assert "arm_6" not in loads  # the paper arm has five joints
    j = loads["bogie_left"]
    assert j["force"].shape == (3,) and j["axis"] == pytest.approx(j["axis"] / np.linalg.norm(j["axis"]))
    assert j["axial_torque"] == pytest.approx(float(j["torque"] @ j["axis"]))
    # the moment is what is left of the torque off the axis
    assert j["moment"] == pytest.approx(np.linalg.norm(j["torque"] - j["axial_torque"] * j["axis"]), abs=1e-9)
    assert sim.state.wheel_motor_torque.shape == (6,) and sim.state.wheel_contact_force.shape == (6, 3)


def test_a_lidar_reads_the_distance_to_a_box_face(tmp_path):
    # one beam straight ahead from 0.3 m up on base_link; a box whose near face is at x = 3
    sim = mobmanip.Simulator(world(tmp_path, '    <lidar name="front" xyz="0 0 0.3" beams="1" azimuth_min_deg="0" '
                                              'azimuth_max_deg="0"/>\n',
                                   extra='  <box name="wall" position="3.5 0 0.5" size="1 4 1"/>\n'),
                             controller=None)
    sim.step(1)
    scan = sim.sensors.lidar("front")
    assert scan.ranges.shape == (1, 1) and scan.sample.present
    origin = scan.pose.translation
    assert scan.ranges[0, 0] == pytest.approx(3.0 - origin[0], abs=1e-3)  # the body sags a little, not pitch
    with pytest.raises(KeyError, match="no lidar named 'back'"):
        sim.sensors.lidar("back")


def test_same_seed_gives_bit_identical_noisy_readings(tmp_path):
    spec = '    <imu accel_noise_density="0.01" gyro_noise_density="0.001"/>\n    <wheel_forces noise="2"/>\n'

    def stream(seed):
        sim = mobmanip.Simulator(world(tmp_path, spec), controller=None, seed=seed)
        out = []
        for _ in range(50):
            sim.step(10)
            r = sim.sensors
            out.append(np.concatenate([r.accel, r.gyro, r.wheel_force.ravel()]))
        return np.array(out)

    a, b = stream(5), stream(5)
    assert a.tobytes() == b.tobytes()
    assert not np.array_equal(a, stream(6))


def test_a_camera_gives_rgb_and_the_depth_of_the_ground_plane(tmp_path):
    # 64 x 48, 60 deg vertical field of view, pitched 30 deg down from 0.7 m, off to the left of the arm
    sim = mobmanip.Simulator(world(tmp_path, '    <camera name="mast" xyz="0.2 0.3 0.7" rpy_deg="0 30 0" width="64" '
                                              'height="48" fov_deg="60" near="0.05" far="30"/>\n'), controller=None)
    sim.step(1)
    image = sim.sensors.camera("mast")
    assert image.sample.present and (image.width, image.height) == (64, 48)
    assert image.rgb.shape == (48, 64, 3) and image.rgb.dtype == np.uint8
    assert image.depth.shape == (48, 64) and image.depth.dtype == np.float32
    assert np.all(np.isinf(image.depth[0]))  # the top row looks above the horizon: sky, no return
    # a ray through pixel (u, v): (1, -t a (2 (u + 0.5) / w - 1), t (1 - 2 (v + 0.5) / h)) in the camera frame
    t, aspect = math.tan(math.radians(30)), 64 / 48
    rotation, origin = image.pose.rotation, image.pose.translation
    for u, v in [(2, 30), (8, 40), (4, 47)]:  # the left edge, below the horizon: the ground plane
        ray = rotation @ np.array([1.0, -t * aspect * (2 * (u + 0.5) / 64 - 1), t * (1 - 2 * (v + 0.5) / 48)])
        expected = -origin[2] / ray[2]  # where the ray meets z = 0, as a depth along the camera's +x
        assert image.depth[v, u] == pytest.approx(expected, rel=0.01), (u, v)
    with pytest.raises(KeyError):
        sim.sensors.camera("hand")


def test_a_camera_the_rover_declares_is_drawn(tmp_path):
    # urdf/rover_sensors.urdf with a camera added to its <sensors>, in a world that declares none
    carrier = rover_urdf("rover_sensors.urdf")
    meshes = os.path.join(os.path.dirname(os.path.dirname(carrier)), "meshes") + "/"
    text = open(carrier).read().replace('filename="../meshes/', 'filename="' + meshes)
    text = text.replace("</sensors>", '<camera name="mast" xyz="0.2 0 0.7" width="32" height="24"/>\n    </sensors>')
    (tmp_path / "carrier.urdf").write_text(text)
    path = tmp_path / "carrier.world"
    path.write_text('<world name="carrier" duration="1">\n  <rover urdf="carrier.urdf"/>\n  <ground/>\n</world>\n')
    sim = mobmanip.Simulator(str(path), controller=None)
    sim.step(1)
    image = sim.sensors.camera("mast")
    assert image.sample.present and image.rgb.shape == (24, 32, 3)
    assert np.isfinite(image.depth).any()  # the ground below the horizon
    assert sim.sensors.lidar("front").sample.present  # the rover's lidar beside it
