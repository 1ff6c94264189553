"""mobmanip.Simulator and mobmanip.run against rover_sim, physics and their own contracts."""

import json
import math
import subprocess

import numpy as np
import pytest

import mobmanip

SUMMARY_KEYS = {"world", "seed", "dt", "steps", "sim_time_s", "wall_time_s", "real_time_factor", "outcome",
                "distance_m", "max_roll_deg", "max_pitch_deg", "min_stability_margin", "final_pose", "goals",
                "frames_written", "interrupted"}


def test_wheels_roll_without_slip_on_flat_ground():
    # body speed = wheel rate x wheel radius (eq. 7 with every wheel at the same rate), within 3 %
    sim = mobmanip.Simulator("flat", controller=None, wheel_radius=0.1)
    sim.set_command(wheel_rate=np.full(6, 2.0))
    sim.step(1000)  # 1 s to come up to speed
    x0, t0 = sim.state.position[0], sim.time
    sim.step(2000)
    speed = (sim.state.position[0] - x0) / (sim.time - t0)
    assert speed == pytest.approx(2.0 * 0.1, rel=0.03)
    assert abs(sim.state.position[1]) < 0.01
    np.testing.assert_allclose(sim.state.wheel_rate, 2.0, atol=0.1)  # instantaneous: contact chatter


def test_state_arrays_have_their_documented_shapes():
    s = mobmanip.Simulator("flat", controller=None).state
    assert s.position.shape == (3,) and s.rotation.shape == (3, 3)
    assert s.wheel_rate.shape == (6,) and s.wheel_centre.shape == (6, 3) and s.wheel_contact.shape == (6,)
    assert s.arm_q.shape == (5,) and s.rocker.shape == (2,)
    np.testing.assert_allclose(s.rotation @ s.rotation.T, np.eye(3), atol=1e-9)
    assert s.rpy[0] == s.roll and s.rpy[2] == s.yaw


def test_on_sand_the_wheels_sink_and_slip_and_the_soil_carries_the_rover():
    sim = mobmanip.Simulator("sand", controller=None)
    assert sim.state.has_soil and not mobmanip.Simulator("flat", controller=None).state.has_soil
    sim.step(2000)  # settle onto the sand
    s = sim.state
    assert s.wheel_sinkage.shape == (6,) and np.all(s.wheel_sinkage > 0.005)
    # at rest the soil's normal forces carry the weight (Newton): their mean over 1 s is m g within 1 %
    total = 0.0
    for _ in range(1000):
        sim.step(1)
        total += sim.state.wheel_soil_force.sum()
    assert total / 1000 == pytest.approx(sim.model.total_mass * 9.81, rel=0.01)
    sim.set_command(wheel_rate=np.full(6, 2.0))
    sim.step(3000)
    assert np.all(sim.state.wheel_slip > 0.0)  # driving on sand slips
    # slower than the rim speed r w: the slip is the lost fraction
    x0, t0 = sim.state.position[0], sim.time
    sim.step(1000)
    assert (sim.state.position[0] - x0) / (sim.time - t0) < 0.97 * 2.0 * 0.1


def test_same_seed_gives_bit_identical_states_and_reset_reproduces_a_fresh_run():
    def trajectory(sim):
        rows = []
        for _ in range(20):
            sim.step(50)
            st = sim.state
            rows.append(np.concatenate([st.position, st.rpy, st.wheel_rate, st.arm_q]))
        return np.array(rows)

    a = trajectory(mobmanip.Simulator("rocks", seed=7))
    b = mobmanip.Simulator("rocks", seed=3)
    trajectory(b)
    b.reset(seed=7)
    assert b.seed == 7 and b.time == 0.0
    assert np.array_equal(a, trajectory(b))
    assert not np.array_equal(a, trajectory(mobmanip.Simulator("rocks", seed=8)))


def test_a_python_controller_equals_commands_set_from_outside():
    # the same constant command, once from a controller at the control rate, once set from outside at
    # the same rate (the world's 100 Hz: every 10 steps)
    class Constant:
        def update(self, state, command):
            command.wheel_rate = np.full(6, 1.5)
            command.steer = np.array([0.2, 0, 0.2, 0.2, 0, 0.2])

    inner = mobmanip.Simulator("flat", controller=Constant())
    outer = mobmanip.Simulator("flat", controller=None)
    inner.step(1500)
    for _ in range(150):
        outer.set_command(wheel_rate=np.full(6, 1.5), steer=[0.2, 0, 0.2, 0.2, 0, 0.2])
        outer.step(10)
    assert np.array_equal(inner.state.position, outer.state.position)


def test_a_callable_controller_and_finishing():
    calls = []

    def controller(state):
        calls.append(state.time)
        return mobmanip.RoverCommand(wheel_rate=np.ones(6))

    sim = mobmanip.Simulator("flat", controller=controller)
    assert sim.step(100) == 100
    # the control rate is the world's (100 Hz): every 10 steps of 1 ms
    assert len(calls) == 10 and calls[1] == pytest.approx(0.01)

    class Done:
        def update(self, state, command):
            pass

        def finished(self):
            return True

    assert mobmanip.Simulator("flat", controller=Done()).step(100) == 0  # finished before the first step


def test_run_writes_the_same_telemetry_as_rover_sim(rover_sim, tmp_path):
    summary = mobmanip.run("rocks", duration=1.5, seed=4, telemetry=tmp_path / "py.csv", summary=tmp_path / "py.json")
    subprocess.run([rover_sim, "--world", "rocks", "--duration", "1.5", "--seed", "4", "--quiet",
                    "--telemetry", str(tmp_path / "cli.csv"), "--summary", str(tmp_path / "cli.json")], check=True,
                   cwd=tmp_path)
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    cli = json.loads((tmp_path / "cli.json").read_text())
    assert SUMMARY_KEYS <= set(summary)
    for key in ("outcome", "distance_m", "final_pose", "steps", "max_pitch_deg"):
        assert summary[key] == cli[key]
    assert json.loads((tmp_path / "py.json").read_text())["distance_m"] == summary["distance_m"]


def test_a_wheel_bench_world_runs_through_run_and_is_refused_by_the_simulator(rover_sim, tmp_path):
    summary = mobmanip.run("wheel_bench", telemetry=tmp_path / "py.csv")
    subprocess.run([rover_sim, "--world", "wheel_bench", "--quiet", "--telemetry", str(tmp_path / "cli.csv")],
                   check=True, cwd=tmp_path)
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert summary["outcome"] == "completed" and len(summary["wheel_bench"]["points"]) == 16
    with pytest.raises(mobmanip.InputError, match=r"wheel_bench.world:\d+: a <wheel_bench> world has no rover"):
        mobmanip.Simulator("wheel_bench")


@pytest.mark.parametrize("world, kinds", [("cameras", {".png"}), ("rover_sensors", {".scan"})])
def test_run_writes_the_same_replay_and_sensor_files_as_rover_sim(rover_sim, tmp_path, world, kinds):
    # cameras.world: two RGB-D cameras, which run() draws as rover_sim does; rover_sensors.world: the
    # lidar its rover declares. The .glb of the same run is the same bytes, and so is every sensor file.
    summary = mobmanip.run(world, duration=0.3, replay=tmp_path / "py.glb", sensors_out=tmp_path / "py", fps=10)
    subprocess.run([rover_sim, "--world", world, "--duration", "0.3", "--fps", "10", "--quiet", "--replay",
                    str(tmp_path / "cli.glb"), "--sensors-out", str(tmp_path / "cli"), "--summary", "/dev/null"],
                   check=True, cwd=tmp_path)
    glb = (tmp_path / "py.glb").read_bytes()
    assert glb[:4] == b"glTF" and int.from_bytes(glb[4:8], "little") == 2
    assert glb == (tmp_path / "cli.glb").read_bytes()
    files = sorted(p.relative_to(tmp_path / "cli") for p in (tmp_path / "cli").rglob("*") if p.is_file())
    assert files and {f.suffix for f in files} == kinds
    assert files == sorted(p.relative_to(tmp_path / "py") for p in (tmp_path / "py").rglob("*") if p.is_file())
    for f in files:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    assert summary["outcome"] in ("completed", "timeout")


def test_run_writes_the_same_replay_page_as_rover_sim(rover_sim, tmp_path):
    # the page and the .glb it embeds, both asked for: the same bytes as rover_sim's --replay-html with --replay
    try:
        mobmanip.run("flat", duration=0.5, fps=10, replay=tmp_path / "py.glb", replay_html=tmp_path / "py.html")
    except mobmanip.InputError as e:
        assert "web viewer (web/mobmanip-replay.js)" in str(e)
        pytest.skip("the package carries no web viewer (built without node and npm)")
    r = subprocess.run([rover_sim, "--world", "flat", "--duration", "0.5", "--fps", "10", "--quiet", "--summary",
                        "/dev/null", "--replay", str(tmp_path / "cli.glb"), "--replay-html", str(tmp_path / "cli.html")],
                       cwd=tmp_path, capture_output=True, text=True)
    if r.returncode == 2 and "without the web viewer" in r.stderr:
        pytest.skip("this rover_sim was built without the web viewer")
    assert r.returncode == 0, r.stderr
    page = (tmp_path / "py.html").read_bytes()
    assert page.startswith(b"<!DOCTYPE html>") and b'id="mobmanip-glb"' in page
    assert page == (tmp_path / "cli.html").read_bytes()
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()


def test_run_refuses_a_replay_path_it_cannot_write_before_the_run(tmp_path):
    (tmp_path / "file").write_text("")
    with pytest.raises(mobmanip.InputError, match="replay"):
        mobmanip.run("flat", duration=0.1, replay=tmp_path / "file" / "r.glb")
    with pytest.raises(mobmanip.InputError, match="replay_html"):
        mobmanip.run("flat", duration=0.1, replay_html=tmp_path / "file" / "r.html")


def test_run_keeps_the_telemetry_when_the_controller_fails(tmp_path):
    def failing(state):
        if state.time > 0.5:
            raise KeyError("controller failed")
        return mobmanip.RoverCommand(wheel_rate=np.ones(6))

    with pytest.raises(KeyError, match="controller failed"):
        mobmanip.run("flat", controller=failing, telemetry=tmp_path / "t.csv")
    rows = (tmp_path / "t.csv").read_text().splitlines()
    assert rows[0].startswith("time") and len(rows) > 10  # the header and the rows up to the failure
    assert float(rows[-1].split(",")[0]) == pytest.approx(0.5, abs=0.02)


def test_overrides_as_keywords_and_as_a_dict():
    assert mobmanip.Simulator("flat", physics__dt=0.0005).dt == 0.0005
    assert mobmanip.Simulator("flat", overrides={"physics.dt": 0.0004}).dt == 0.0004
    keys = {p["key"] for p in mobmanip.parameters()}
    assert {"physics.dt", "wheel_radius", "friction"} <= keys


def test_bad_input_raises_with_the_value_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="no world file 'no_such_world'"):
        mobmanip.Simulator("no_such_world")
    with pytest.raises(mobmanip.InputError, match="unknown key 'bogus'"):
        mobmanip.Simulator("flat", bogus=1)
    with pytest.raises(mobmanip.InputError, match="wheel_radius=x: bad number 'x'"):
        mobmanip.Simulator("flat", wheel_radius="x")
    world = tmp_path / "bad.world"
    world.write_text('<?xml version="1.0"?>\n<world name="bad">\n  <physics dt="0.001" colour="red"/>\n</world>\n')
    with pytest.raises(mobmanip.InputError, match=r"bad\.world:3: .*colour"):
        mobmanip.Simulator(str(world))
    assert issubclass(mobmanip.InputError, ValueError) and issubclass(mobmanip.InputError, mobmanip.Error)
    sim = mobmanip.Simulator("flat", controller=None)
    with pytest.raises(ValueError, match=r"wheel_rate: expected shape \(6,\), got shape \(2,\)"):
        sim.set_command(wheel_rate=[1, 2])
    with pytest.raises(ValueError, match="steer: not finite"):
        sim.set_command(steer=[0, 0, math.nan, 0, 0, 0])
    with pytest.raises(TypeError, match="wheel_rate: expected numbers"):
        sim.set_command(wheel_rate="fast")
    with pytest.raises(ValueError, match="arm_q has 4 values"):
        sim.set_command(arm_q=np.zeros(4))
    with pytest.raises(ValueError, match="n: must be >= 0"):
        sim.step(-1)
    with pytest.raises(ValueError, match="runs a controller"):
        mobmanip.Simulator("flat").set_command(wheel_rate=np.zeros(6))
    with pytest.raises(TypeError, match="controller"):
        mobmanip.Simulator("flat", controller=42)
    with pytest.raises(ValueError, match="seed: must be >= 0"):
        mobmanip.Simulator("flat", seed=-3)


def test_the_terrain_follows_its_own_seed_and_not_the_worlds():
    base = mobmanip.Simulator("terrain", controller=None)
    points = [(5.0, 1.5), (9.0, -1.0), (-4.0, 6.0)]
    heights = [base.terrain_height(x, y) for x, y in points]
    assert heights == [mobmanip.Simulator("terrain", seed=99).terrain_height(x, y) for x, y in points]
    other = mobmanip.Simulator("terrain", terrain__seed=8)
    assert all(abs(h - other.terrain_height(x, y)) > 1e-6 for h, (x, y) in zip(heights, points))


def test_ctrl_c_ends_a_long_run_with_its_outputs_written(tmp_path):
    # a child process runs a long mission and gets SIGINT: KeyboardInterrupt, and the summary says interrupted
    import signal
    import sys
    import time
    code = ("import mobmanip, sys\n"
            "try:\n"
            "    mobmanip.run('terrain', duration=600, summary=sys.argv[1])\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted')\n")
    child = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "s.json")], stdout=subprocess.PIPE, text=True)
    time.sleep(2.0)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert out.strip() == "interrupted"
    assert json.loads((tmp_path / "s.json").read_text())["interrupted"] is True
