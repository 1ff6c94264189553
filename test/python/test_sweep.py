"""mobmanip.sweep: a grid of runs in worker processes, as a table."""

import pytest

import mobmanip


def test_a_grid_runs_every_point_and_seed_and_matches_single_runs():
    table = mobmanip.sweep("flat", params={"speed": [0.1, 0.3]}, seeds=[1, 2], duration=1.0, processes=2,
                           as_frame=False)
    assert [(r["speed"], r["seed"]) for r in table] == [("0.1", 1), ("0.1", 2), ("0.3", 1), ("0.3", 2)]
    assert all(r["error"] == "" for r in table)
    # each row is the run it names: a run in this process gives the same summary
    for row in (table[0], table[3]):
        single = mobmanip.run("flat", duration=1.0, seed=row["seed"], speed=float(row["speed"]))
        assert row["distance_m"] == single["distance_m"]
        assert row["final_pose_x"] == single["final_pose"]["x"]
        # the loads' peaks flatten to loads_<key> and loads_<joint>_<key>
        assert row["loads_max_normal_force_n"] == single["loads"]["max_normal_force_n"]
        assert row["loads_arm_5_max_moment_nm"] == single["loads"]["joints"]["arm_5"]["max_moment_nm"]
    # a faster commanded speed goes farther in the same time (the grid value reached the run)
    assert table[2]["distance_m"] > table[0]["distance_m"] * 1.5


def test_ranges_failures_and_the_table_type():
    table = mobmanip.sweep("flat", params={"wheel_radius": "0.08:0.12:0.02", "friction": ["1.0", "x"]},
                           duration=0.2, processes=1, as_frame=False)
    assert [r["wheel_radius"] for r in table[::2]] == ["0.08", "0.1", "0.12"]
    failed = [r for r in table if r["friction"] == "x"]
    assert len(failed) == 3 and all("bad number 'x'" in r["error"] for r in failed)
    pandas = pytest.importorskip("pandas")
    frame = mobmanip.sweep("flat", params={"speed": [0.2]}, duration=0.2, processes=1)
    assert isinstance(frame, pandas.DataFrame) and list(frame["speed"]) == ["0.2"]


def test_a_malformed_grid_is_a_value_error():
    with pytest.raises(ValueError, match="step 0 does not go from 0.1 to 0.3"):
        mobmanip.sweep("flat", params={"speed": "0.1:0.3:0"})
    with pytest.raises(ValueError, match="empty list"):
        mobmanip.sweep("flat", params={"speed": []})
