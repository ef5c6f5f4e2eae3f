"""gaplan.Robot, gaplan.StaticMap and gaplan.LaserPerception, and Planner.plan's velocity
command (issue 26, item 7). Every expected number is worked by hand in the comment beside it."""
import math
import os

import numpy as np
import pytest

import gaplan

MAPS = os.path.join(os.path.dirname(__file__), "..", "..", "data", "maps")
INF = math.inf


def unicycle(**kw):
    args = dict(radius=0.2, max_speed=1.0, sensor_range=4.0, max_angular_speed=2.0, max_accel=1.0,
                max_angular_accel=5.0)
    args.update(kw)
    return gaplan.Robot("unicycle", **args)


# ---- Robot ----

def test_robot_keeps_what_it_is_given():
    r = unicycle(position=(1.0, 2.0), heading=0.5, velocity=(0.3, -0.1), goal_tolerance=0.25)
    assert (r.model, r.radius, r.max_speed, r.sensor_range) == ("unicycle", 0.2, 1.0, 4.0)
    assert (r.max_angular_speed, r.max_accel, r.max_angular_accel) == (2.0, 1.0, 5.0)
    assert (r.position, r.heading, r.velocity, r.goal_tolerance) == ((1.0, 2.0), 0.5, (0.3, -0.1), 0.25)
    h = gaplan.Robot()  # today's robot: holonomic, no limits besides max_speed
    assert (h.model, h.max_accel, h.goal_tolerance, h.velocity) == ("holonomic", INF, None, (0.0, 0.0))


def test_a_refused_change_leaves_the_robot_as_it_was():
    r = unicycle(position=(1.0, 2.0))
    with pytest.raises(ValueError, match=r"^position: must be finite \(got \[nan, 2\]\)$"):
        r.position = (math.nan, 2.0)
    with pytest.raises(ValueError, match="^heading: must be finite"):
        r.heading = math.inf
    with pytest.raises(ValueError, match="^velocity: must be finite$"):
        r.velocity = (0.0, math.nan)
    assert (r.position, r.heading, r.velocity) == ((1.0, 2.0), 0.0, (0.0, 0.0))


# ---- Planner.plan's command ----

def test_a_unicycle_from_rest_speeds_up_within_max_accel():
    # Open floor, the goal 5 m ahead: the planner wants full speed; from rest the command is
    # at most max_accel x time_step = 1 x 0.4 = 0.4 m/s, and |w| at most 5 x 0.4 = 2 rad/s.
    r = unicycle(position=(1.0, 5.0))
    out = gaplan.Planner("ga", seed=1).plan(r, (6.0, 5.0), time_step=0.4, bounds=((0, 0), (10, 10)))
    v, w = out["command"]
    assert out["ok"] and v == pytest.approx(0.4, abs=1e-12) and abs(w) <= 2.0
    # Driving at 0.4 already: the next cycle may add another 0.4 (0.8 m/s, under max_speed 1).
    r.velocity = (0.4, 0.0)
    v2, _ = gaplan.Planner("ga", seed=1).plan(r, (6.0, 5.0), time_step=0.4, bounds=((0, 0), (10, 10)))["command"]
    assert 0.4 < v2 <= 0.8 + 1e-12


def test_a_unicycle_facing_away_turns_on_the_spot():
    # The goal straight behind (heading 0, goal at -x): the tracker turns on the spot past its
    # rotate angle; v stays 0, w takes the limit reachable from rest, 5 x 0.4 = 2 rad/s.
    r = unicycle(position=(5.0, 5.0), heading=0.0)
    v, w = gaplan.Planner("straight").plan(r, (1.0, 5.0), time_step=0.4, bounds=((0, 0), (10, 10)))["command"]
    assert v == 0.0 and abs(w) == pytest.approx(2.0)


def test_a_holonomic_robot_gets_vx_vy():
    # The old call (a point, no limits): the command drives the plan's first step in one
    # cycle: next (1, 0) from (0, 0) over time_step 1 -> (1, 0) m/s. And it is the same
    # command with a Robot that says the same.
    out = gaplan.Planner("straight").plan((0, 0), (5, 0), bounds=((-10, -10), (10, 10)))
    assert out["next"] == (1.0, 0.0) and out["command"] == (1.0, 0.0)
    r = gaplan.Robot(position=(0, 0))
    assert gaplan.Planner("straight").plan(r, (5, 0), bounds=((-10, -10), (10, 10)))["command"] == (1.0, 0.0)
    # With max_accel 0.5 from rest: |(vx, vy)| <= 0.5 x 1.
    r = gaplan.Robot(position=(0, 0), max_accel=0.5)
    vx, vy = gaplan.Planner("straight").plan(r, (5, 0), bounds=((-10, -10), (10, 10)))["command"]
    assert math.hypot(vx, vy) <= 0.5 + 1e-12 and vx > 0


def test_the_robot_and_the_old_arguments_do_not_mix():
    r = unicycle(position=(1.0, 5.0))
    for arg in ("robot_radius", "max_speed", "sensor_range"):
        with pytest.raises(ValueError, match=f"^{arg}: the Robot has it; leave {arg} out$"):
            gaplan.Planner("straight").plan(r, (6, 5), bounds=((0, 0), (10, 10)), **{arg: 1.0})


# ---- StaticMap ----

# A 10 x 10 m room at 0.5 m a cell, origin (-5, -5): 20 x 20 cells. A wall one cell thick at
# column 10 (x in [0, 0.5]) from the bottom up to row 14 (y up to -5 + 15 x 0.5 = 2.5),
# leaving a door above it (y in [2.5, 5]).
def wall_cells():
    cells = np.zeros((20, 20), dtype=np.uint8)  # [y, x], row 0 at the bottom
    cells[0:15, 10] = 1
    return cells


def wall_map():
    return gaplan.StaticMap(wall_cells(), 0.5, origin=(-5.0, -5.0))


def test_an_array_map_cell_lookup_and_distance_worked_by_hand():
    m = wall_map()
    assert (m.width, m.height, m.resolution, m.origin) == (20, 20, 0.5, (-5.0, -5.0))
    assert np.array_equal(m.occupied, wall_cells())
    # (0.25, 0): x (0.25 + 5) / 0.5 = 10.5 -> column 10; y 5 / 0.5 = 10 -> row 10.
    assert m.cell((0.25, 0.0)) == (10, 10)
    assert m.cell((-5.0, -5.0)) == (0, 0) and m.cell((4.999, 4.999)) == (19, 19)
    assert m.cell((5.0, 0.0)) is None and m.cell((-5.01, 0.0)) is None  # off the grid
    assert m.occupied_at((0.25, 2.4)) and not m.occupied_at((0.25, 2.6))  # the wall's top, 2.5
    assert not m.occupied_at((0.6, 0.0)) and not m.occupied_at((-0.1, 0.0))
    assert m.distance((-1.0, 0.0)) == pytest.approx(1.0)  # to the wall's left side, x = 0
    assert m.distance((0.25, 3.5)) == pytest.approx(1.0)  # to its top, y = 2.5
    assert m.distance((1.5, 3.5)) == pytest.approx(math.sqrt(2.0))  # to its corner (0.5, 2.5)
    assert m.distance((0.25, 0.0)) == 0.0  # inside
    assert m.distance((-1.0, 0.0), limit=0.5) == 0.5  # not looked at past the limit
    assert gaplan.StaticMap([[0, 0], [0, 0]], 1.0).distance((0.5, 0.5)) == INF  # nothing occupied
    # ROS's unknown (-1) and occupied (100) are both occupied; 0 is free.
    assert np.array_equal(gaplan.StaticMap([[-1, 0, 100]], 1.0).occupied, [[1, 0, 1]])


def write_map(folder, cells, resolution, origin):
    """A map_server map as map_saver writes it: P5, occupied 0, free 254, the top row first."""
    h, w = cells.shape
    pixels = np.where(cells[::-1] != 0, 0, 254).astype(np.uint8)
    (folder / "wall.pgm").write_bytes(f"P5\n{w} {h}\n255\n".encode() + pixels.tobytes())
    (folder / "wall.yaml").write_text(
        f"image: wall.pgm\nresolution: {resolution}\norigin: [{origin[0]}, {origin[1]}, 0.0]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return folder / "wall.yaml"


def test_a_yaml_map_is_the_same_grid_as_its_array(tmp_path):
    m = gaplan.StaticMap.load(write_map(tmp_path, wall_cells(), 0.5, (-5.0, -5.0)))
    assert (m.width, m.height, m.resolution, m.origin) == (20, 20, 0.5, (-5.0, -5.0))
    assert np.array_equal(m.occupied, wall_cells())  # the image's top row is the grid's row 19
    assert m.occupied_at((0.25, -4.9)) and not m.occupied_at((0.25, 4.9))


def test_the_rooms_map_reads_as_its_pgm_says():
    # data/maps/rooms.pgm read here byte by byte: 254 free, 0 occupied, 205 unknown
    # (occupied), the image's row 0 the top (grid row height - 1).
    m = gaplan.StaticMap.load(os.path.join(MAPS, "rooms.yaml"))
    raw = open(os.path.join(MAPS, "rooms.pgm"), "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; comments start with '#'
        while raw[pos:pos + 1].isspace():
            pos += 1
        if raw[pos:pos + 1] == b"#":
            pos = raw.index(b"\n", pos)
            continue
        end = pos
        while not raw[end:end + 1].isspace():
            end += 1
        fields.append(raw[pos:end])
        pos = end
    w, h = int(fields[1]), int(fields[2])
    image = np.frombuffer(raw[pos + 1:pos + 1 + w * h], dtype=np.uint8).reshape(h, w)
    assert (m.width, m.height, m.resolution, m.origin) == (w, h, 0.05, (0.0, 0.0)) == (400, 240, 0.05, (0.0, 0.0))
    assert np.array_equal(m.occupied, (image[::-1] != 254).astype(np.uint8))
    for (x, y) in [(0.025, 0.025), (10.0, 6.0), (19.975, 11.975), (3.3, 7.7)]:
        col, row = int(x / 0.05), int(y / 0.05)
        assert m.cell((x, y)) == (col, row)
        assert m.occupied_at((x, y)) == (image[h - 1 - row, col] != 254)


# ---- LaserPerception ----

def box_scan(origin, heading, beams, box, max_range):
    """Ranges from origin to the axis-aligned box ((x0, y0), (x1, y1)) (the slab method),
    beams round from heading - pi; inf where the box is not within max_range."""
    (x0, y0), (x1, y1) = box
    a = heading - math.pi + np.arange(beams) * (2 * math.pi / beams)
    u = np.stack([np.cos(a), np.sin(a)], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.stack([(x0 - origin[0]) / u[:, 0], (x1 - origin[0]) / u[:, 0]])
        ty = np.stack([(y0 - origin[1]) / u[:, 1], (y1 - origin[1]) / u[:, 1]])
    near = np.maximum(np.nanmin(tx, axis=0), np.nanmin(ty, axis=0))
    far = np.minimum(np.nanmax(tx, axis=0), np.nanmax(ty, axis=0))
    r = np.where((near <= far) & (near >= 0), near, np.inf)
    return np.where(r <= max_range, r, np.inf)


def test_returns_the_map_explains_are_dropped_the_rest_are_static_points():
    m = wall_map()
    r = unicycle(position=(-1.0, 0.0), heading=0.3)
    scan = box_scan((-1.0, 0.0), 0.3, 360, ((0.0, -5.0), (0.5, 2.5)), 4.0)
    assert np.isfinite(scan).sum() > 20  # the wall is 1 m away: many beams hit it
    knows = gaplan.LaserPerception(r, 0.25, beams=360, angle_min=-math.pi,
                                   angle_increment=2 * math.pi / 360, range_max=4.0, range_noise=0.0)
    knows.update(scan, r, 0.0, static_map=m)
    assert len(knows.static_points()) == 0 and len(knows.obstacles()["ids"]) == 0
    blind = gaplan.LaserPerception(r, 0.25, beams=360, angle_min=-math.pi,
                                   angle_increment=2 * math.pi / 360, range_max=4.0, range_noise=0.0)
    blind.update(scan, r, 0.0)
    pts = blind.static_points()
    # Without the map the wall is static structure: its returns, on the wall's face x = 0
    # (within rounding), kept at least point_spacing 0.01 x 4 m = 4 cm apart.
    assert len(pts) > 10 and np.allclose(pts[:, 0], 0.0, atol=1e-9)
    assert np.all(np.linalg.norm(np.diff(pts, axis=0), axis=1) >= 0.04 - 1e-12)


def test_a_walker_is_tracked_from_scans_with_a_velocity():
    # A disc of radius 0.3 walking +y at 1 m/s, 2 m ahead of a robot at rest; 0.25 s scans.
    # After the tracker's 3 hits confirm it, it is a moving obstacle near where it is, its
    # velocity near (0, 1).
    r = unicycle(position=(0.0, 0.0))
    p = gaplan.LaserPerception(r, 0.25, beams=720, angle_min=-math.pi,
                               angle_increment=2 * math.pi / 720, range_max=4.0, range_noise=0.0)
    a = -math.pi + np.arange(720) * (2 * math.pi / 720)
    u = np.stack([np.cos(a), np.sin(a)], axis=1)
    seen = []
    for k in range(8):
        t = 0.25 * k
        c = np.array([2.0, -1.0 + t])
        b = u @ -c
        disc = b * b - (c @ c - 0.09)
        ranges = np.where((disc >= 0) & (b < 0), -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        p.update(ranges, r, t)
        seen.append(p.obstacles())
    assert len(seen[0]["ids"]) == 0  # one hit is a tentative track, not yet an obstacle
    last = seen[-1]
    assert list(last["ids"]) == [1]
    assert np.linalg.norm(last["positions"][0] - [2.0, 0.75]) < 0.1
    assert np.linalg.norm(last["velocities"][0] - [0.0, 1.0]) < 0.2
    assert 0.2 < last["radii"][0] < 0.45
    # A clockwise laser (negative increment) gives the same ranges reversed: the same track.
    q = gaplan.LaserPerception(r, 0.25, beams=720, angle_min=math.pi - 2 * math.pi / 720,
                               angle_increment=-2 * math.pi / 720, range_max=4.0, range_noise=0.0)
    for k in range(8):
        t = 0.25 * k
        c = np.array([2.0, -1.0 + t])
        b = u @ -c
        disc = b * b - (c @ c - 0.09)
        ranges = np.where((disc >= 0) & (b < 0), -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        q.update(ranges[::-1].copy(), r, t)
    assert np.allclose(q.obstacles()["positions"], last["positions"], atol=1e-9)
    # reset() forgets the tracks.
    p.reset()
    assert p.time is None and len(p.obstacles()["ids"]) == 0


def test_a_unicycle_goes_round_the_wall_through_the_door():
    # From (-3, -3) to (3, -3), the wall between them up to y = 2.5: any way round passes
    # the door, y >= 2.5 + radius at x in [0, 0.5], and never touches the wall.
    m = wall_map()
    dt = 0.25
    r = unicycle(position=(-3.0, -3.0), heading=0.0, goal_tolerance=0.2)
    planner = gaplan.Planner("ga", seed=2)
    goal = (3.0, -3.0)
    x, y, h = -3.0, -3.0, 0.0
    crossed_at = None
    for k in range(400):
        if math.hypot(x - goal[0], y - goal[1]) <= 0.2:
            break
        v, w = planner.plan(r, goal, time_step=dt, static_map=m, time=k * dt)["command"]
        for j in range(1, 9):  # the arc, sampled
            s = dt * j / 8
            px, py = (x + v * s * math.cos(h), y + v * s * math.sin(h)) if abs(w) < 1e-9 else (
                x + v / w * (math.sin(h + w * s) - math.sin(h)), y - v / w * (math.cos(h + w * s) - math.cos(h)))
            assert m.distance((px, py), limit=1.0) >= 0.2 - 1e-6, (k, px, py)
            if crossed_at is None and px >= 0.25:
                crossed_at = py
        if abs(w) < 1e-9:
            x, y = x + v * dt * math.cos(h), y + v * dt * math.sin(h)
        else:
            x, y = x + v / w * (math.sin(h + w * dt) - math.sin(h)), y - v / w * (math.cos(h + w * dt) - math.cos(h))
        h += w * dt
        r.position, r.heading, r.velocity = (x, y), h, (v, w)
    assert math.hypot(x - goal[0], y - goal[1]) <= 0.2, (k, x, y)
    assert crossed_at is not None and crossed_at >= 2.5 + 0.2 - 1e-6
