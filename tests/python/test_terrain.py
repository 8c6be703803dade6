"""Terrain from Python: height maps against literal formulas, the boards' geometry as docs/terrain.md
states it, terrain files written and read back, a terrain walk equal to `legik walk --terrain`."""
import json
import math
import subprocess

import numpy as np
import pytest

import legik
from conftest import LITTLEDOG, requires_sim
from test_walk import SUMMARY_KEYS


def test_height_map_is_bilinear_between_grid_points_and_flat_outside():
    # heights[i, j] at x = x0 + j r, y = y0 + i r.
    h = legik.HeightMap(np.array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]]), 0.5, [1.0, -1.0])
    assert h.heights.shape == (2, 3) and h.resolution == 0.5 and list(h.origin) == [1.0, -1.0]
    assert h.height(1.5, -1.0) == 1.0 and h.height(1.0, -0.5) == 3.0  # grid points (0, 1), (1, 0)
    assert h.height(1.25, -0.75) == pytest.approx((0 + 1 + 3 + 4) / 4, abs=1e-12)  # a cell's centre
    assert h.height(1.1, -0.9) == pytest.approx(0.8 * 0.8 * 0 + 0.2 * 0.8 * 1 + 0.8 * 0.2 * 3 + 0.2 * 0.2 * 4, abs=1e-12)
    assert h.height(0.0, 0.0) == 0.0 and h.height(5.0, -0.75) == 0.0  # outside the grid
    assert legik.HeightMap().empty and legik.HeightMap().height(0.3, 0.1) == 0.0


def test_height_map_normal_of_a_plane():
    a, b, r = 0.2, -0.1, 0.01
    x, y = np.meshgrid(np.arange(20) * r, np.arange(10) * r)
    h = legik.HeightMap(a * x + b * y, r, [0.0, 0.0])
    n = h.normal(0.1, 0.05)
    np.testing.assert_allclose(n, np.array([-a, -b, 1.0]) / math.sqrt(a * a + b * b + 1), atol=1e-12)


def test_bad_height_maps_are_refused():
    with pytest.raises(legik.InvalidArgument, match="resolution"):
        legik.HeightMap(np.zeros((2, 2)), 0.0, [0.0, 0.0])
    with pytest.raises(legik.InvalidArgument):
        legik.HeightMap(np.array([[0.0, float("nan")], [0.0, 0.0]]), 0.01, [0.0, 0.0])


def test_boards_as_the_readme_states_them():
    assert set(legik.board_names()) == {"flat", "slope", "steps", "rocks", "barrier", "gap", "mesa", "rock_field"}
    mesa = legik.board("mesa")  # a 10.7 cm platform from x = 0.25 to 0.55 m
    assert mesa.map.height(0.40, 0.0) == pytest.approx(0.107, abs=1e-12)
    assert mesa.map.height(0.10, 0.0) == 0.0 and mesa.map.height(0.70, 0.0) == 0.0
    assert mesa.length == pytest.approx(0.55 + 0.2, abs=0.005)  # the last feature's end + 0.2 m
    barrier = legik.board("barrier")  # 6 cm high, 8 cm deep at x = 0.25 m
    assert barrier.map.height(0.29, 0.1) == pytest.approx(0.06, abs=1e-12)
    assert barrier.map.height(0.20, 0.1) == 0.0 and barrier.map.height(0.38, 0.1) == 0.0
    rocks1, rocks2 = legik.board("rocks", seed=1).map.heights, legik.board("rocks", seed=2).map.heights
    assert rocks1.min() >= 0.0 and rocks1.max() <= 0.03 and not np.array_equal(rocks1, rocks2)
    assert legik.crossing_cycles(mesa, 0.08) == math.ceil(mesa.length / 0.08)
    with pytest.raises(legik.InvalidArgument, match="moon"):
        legik.board("moon")


def test_terrain_file_round_trip(tmp_path):
    board = legik.board("rocks", seed=4)
    path = tmp_path / "rocks4.terrain.json"
    legik.save_terrain(board.map, str(path), friction=0.4)
    loaded = legik.load_terrain(str(path))
    np.testing.assert_array_equal(loaded.map.heights, board.map.heights)  # doubles written to round-trip
    assert loaded.friction == 0.4 and loaded.name == str(path)
    assert loaded.length == pytest.approx(legik.crossing_length(board.map), abs=1e-15)
    assert legik.load_terrain("mesa").map.height(0.4, 0.0) == pytest.approx(0.107, abs=1e-12)  # a name, too
    bad = tmp_path / "bad.terrain.json"
    bad.write_text('{"resolution": 0.1, "origin": [0, 0], "heights": [[0, 0], [0]]}')
    with pytest.raises(legik.ModelError, match="bad.terrain.json: ragged heights"):
        legik.load_terrain(str(bad))


def test_walk_settings_on_a_terrain(robot, tmp_path):
    requires_sim()
    mesa = legik.board("mesa")
    settings = legik.walk_settings(robot, "method1", terrain="mesa")
    assert settings["cycles"] == legik.crossing_cycles(mesa, settings["stride"])  # cycles None: cross it
    assert legik.walk_settings(robot, "method1", 3, terrain=mesa)["cycles"] == 3
    np.testing.assert_array_equal(settings["terrain"].heights, mesa.map.heights)
    assert legik.walk_settings(robot)["terrain"] is None and legik.walk_settings(robot)["cycles"] == 1
    # A terrain file's friction is the ground's, unless floor_friction is given.
    path = tmp_path / "icy.terrain.json"
    legik.save_terrain(mesa.map, str(path), friction=0.3)
    assert legik.walk_settings(robot, terrain=path)["floor_friction"] == 0.3  # a pathlib.Path too
    assert legik.walk_settings(robot, terrain=path, floor_friction=0.9)["floor_friction"] == 0.9
    with pytest.raises(legik.InvalidArgument, match="map-error needs --terrain"):
        legik.walk_settings(robot, map_error=0.01)
    with pytest.raises(legik.InvalidArgument, match="map-error must be in"):
        legik.walk_settings(robot, terrain="rocks", map_error=0.5)  # the command line's message
    with pytest.raises(TypeError, match="terrain must be"):
        legik.walk_settings(robot, terrain=3)


def test_terrain_walk_as_the_command_line(robot, cli, tmp_path):
    requires_sim()
    walked = legik.walk(robot, "method3", 3, terrain="barrier")  # 3 cycles: the front feet step onto it
    subprocess.run([cli, "walk", "--terrain", "barrier", "--cycles", "3", "--no-figures", "--no-physics-floor",
                    "--robot", LITTLEDOG, "--out", str(tmp_path)], check=True, capture_output=True)
    summary = json.loads((tmp_path / "summary.json").read_text())[0]
    assert not walked["fell"]
    for key in ("distance_m", "cog_xy_rms_m", "stance_slip_max", "min_swing_clearance_m", "early_touchdowns"):
        assert walked[SUMMARY_KEYS[key]] == summary[key], key
    # The planned footholds: each foot centre at its start height above the map (legs differ
    # by their stance: ~0.02 mm).
    f = walked["footholds"]
    barrier = legik.board("barrier").map
    above = f["position"][:, 2] - np.array([barrier.height(x, y) for x, y in f["position"][:, :2]])
    for leg in range(4):
        np.testing.assert_allclose(above[f["leg"] == leg], above[f["leg"] == leg][0], atol=1e-9)
    assert len(f["leg"]) == 3 * 4
    # The front feet step onto the barrier's 6 cm top; the swings there clear it by the clearance.
    onto = f["position"][:, 2] > 0.06
    assert onto.sum() == 2
    assert f["apex"][onto].min() >= 0.06 + robot.foot_radius + walked["settings"]["terrain_clearance"]
    assert (f["apex"] > f["position"][:, 2]).all()
