#!/usr/bin/env python3
"""Draws data/maps/sandbox.{pgm,yaml} and depot.{pgm,yaml}: stand-ins for Nav2's
TurtleBot3 sandbox map (384 x 384 cells at 0.05 m) and its depot map (604 x 307 at
0.05 m), of the same sizes and resolution. They are not those maps (this tree has no
copy of them): floor plans generated here, deterministically (a fixed-seed generator
of its own, so every run of this script writes the same bytes), with what a SLAM map
of a building holds: unknown space around the building (grey 205, which gaplan reads
as occupied), walls with doors, rooms, furniture, clutter and speckles of noise.

  sandbox: a 17.6 m square lab: in its west half a hexagonal arena (the TurtleBot3
  world's shape) with nine pillars and two openings, boxes around it; a wall with
  three doors; in its east half a corridor and four rooms with doors, tables, chairs
  and boxes.
  depot: a 29.2 x 14.35 m warehouse: five rows of shelves with a cross aisle and
  columns, a dock with pallets, and an office block (a wall with two doors, a
  corridor, four rooms with desks).

Each map also gets a scenario beside it (sandbox.json, depot.json): the rooms suite's
robot (radius 0.2 m, 2 m/s, 0.05 s cycles, sensor 3 m) from one corner to a room at
the far end, ten moving discs (radius 0.25, 0.3 to 0.8 m/s). The script checks that a
way exists for the robot's disc.

Usage: scripts/draw_nav2_maps.py [OUT_DIR]   (default data/maps)"""
import json
import math
import os
import sys
from collections import deque

RES = 0.05
FREE, WALL, UNKNOWN = 0, 1, 2


class Rng:
    """xorshift64*: the same numbers on every Python."""

    def __init__(self, seed):
        self.s = seed or 1

    def next(self):
        s = self.s
        s ^= (s >> 12)
        s ^= (s << 25) & 0xFFFFFFFFFFFFFFFF
        s ^= (s >> 27)
        self.s = s
        return (s * 0x2545F4914F6CDD1D) & 0xFFFFFFFFFFFFFFFF

    def uniform(self, lo, hi):
        return lo + (hi - lo) * (self.next() >> 11) / float(1 << 53)


class Map:
    def __init__(self, w, h, keep):
        self.w, self.h = w, h
        self.g = [[UNKNOWN] * w for _ in range(h)]  # row 0 at the bottom (y up)
        self.keep = keep  # points clutter and speckles stay 1 m from (start, goal)

    def cells(self, x0, y0, x1, y1):
        """The cells whose centres lie in [x0, x1] x [y0, y1] (metres)."""
        cx0 = max(0, math.ceil(x0 / RES - 0.5))
        cx1 = min(self.w - 1, math.floor(x1 / RES - 0.5))
        cy0 = max(0, math.ceil(y0 / RES - 0.5))
        cy1 = min(self.h - 1, math.floor(y1 / RES - 0.5))
        for y in range(cy0, cy1 + 1):
            for x in range(cx0, cx1 + 1):
                yield x, y

    def paint(self, x0, y0, x1, y1, v):
        for x, y in self.cells(x0, y0, x1, y1):
            self.g[y][x] = v

    def block(self, x0, y0, x1, y1):
        self.paint(x0, y0, x1, y1, WALL)

    def clear(self, x0, y0, x1, y1):
        self.paint(x0, y0, x1, y1, FREE)

    def disc(self, cx, cy, r):
        for x, y in self.cells(cx - r, cy - r, cx + r, cy + r):
            if math.hypot((x + 0.5) * RES - cx, (y + 0.5) * RES - cy) <= r:
                self.g[y][x] = WALL

    def segment(self, a, b, t):
        """A wall of thickness t along a-b."""
        (ax, ay), (bx, by) = a, b
        lx, ly = bx - ax, by - ay
        l2 = lx * lx + ly * ly
        for x, y in self.cells(min(ax, bx) - t, min(ay, by) - t, max(ax, bx) + t, max(ay, by) + t):
            px, py = (x + 0.5) * RES - ax, (y + 0.5) * RES - ay
            s = max(0.0, min(1.0, (px * lx + py * ly) / l2))
            if math.hypot(px - s * lx, py - s * ly) <= t / 2:
                self.g[y][x] = WALL

    def room(self, x0, y0, x1, y1, t=0.15):
        """Clears the inside and walls it."""
        self.clear(x0, y0, x1, y1)
        self.block(x0, y0, x1, y0 + t)
        self.block(x0, y1 - t, x1, y1)
        self.block(x0, y0, x0 + t, y1)
        self.block(x1 - t, y0, x1, y1)

    def free_around(self, cx, cy, r):
        if any(math.hypot(cx - kx, cy - ky) < r + 1.0 for kx, ky in self.keep):
            return False
        return all(self.g[y][x] == FREE for x, y in self.cells(cx - r, cy - r, cx + r, cy + r))

    def clutter(self, rng, x0, y0, x1, y1, n, lo, hi, keep):
        """n boxes of sides in [lo, hi], each with `keep` free all round (so no door shuts)."""
        placed = 0
        for _ in range(200 * n):
            if placed == n:
                break
            sx, sy = rng.uniform(lo, hi), rng.uniform(lo, hi)
            cx, cy = rng.uniform(x0 + sx, x1 - sx), rng.uniform(y0 + sy, y1 - sy)
            if self.free_around(cx, cy, max(sx, sy) / 2 + keep):
                self.block(cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2)
                placed += 1

    def speckles(self, rng, n):
        """Single occupied cells of sensor noise, in open floor."""
        placed = 0
        for _ in range(200 * n):
            if placed == n:
                break
            x, y = int(rng.uniform(0, self.w)), int(rng.uniform(0, self.h))
            cx, cy = (x + 0.5) * RES, (y + 0.5) * RES
            if self.free_around(cx, cy, 0.6):
                self.g[y][x] = WALL
                placed += 1

    def reachable(self, start, goal, radius):
        """Whether the disc's centre can go from start to goal (4-connected cells whose
        centres are at least radius + half a cell's diagonal from every non-free cell)."""
        k = math.ceil(radius / RES + 1)
        near = [(dx, dy) for dx in range(-k, k + 1) for dy in range(-k, k + 1)
                if math.hypot(dx, dy) * RES <= radius + 0.71 * RES + RES]
        blocked = [[False] * self.w for _ in range(self.h)]
        for y in range(self.h):
            for x in range(self.w):
                if self.g[y][x] != FREE:
                    for dx, dy in near:
                        if 0 <= x + dx < self.w and 0 <= y + dy < self.h:
                            blocked[y + dy][x + dx] = True
        s = (int(start[0] / RES), int(start[1] / RES))
        t = (int(goal[0] / RES), int(goal[1] / RES))
        if blocked[s[1]][s[0]] or blocked[t[1]][t[0]]:
            return False
        seen = {s}
        q = deque([s])
        while q:
            x, y = q.popleft()
            if (x, y) == t:
                return True
            for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if 0 <= nx < self.w and 0 <= ny < self.h and not blocked[ny][nx] and (nx, ny) not in seen:
                    seen.add((nx, ny))
                    q.append((nx, ny))
        return False

    def write(self, out, name, comment):
        with open(os.path.join(out, name + ".pgm"), "wb") as f:
            f.write(b"P5\n# %s\n%d %d\n255\n" % (comment.encode(), self.w, self.h))
            value = {FREE: 254, WALL: 0, UNKNOWN: 205}
            for y in reversed(range(self.h)):  # the image's first row is the map's top
                f.write(bytes(value[v] for v in self.g[y]))
        with open(os.path.join(out, name + ".yaml"), "w") as f:
            f.write("image: %s.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n" % name)


def sandbox():
    rng = Rng(384)
    start, goal = (2.0, 2.2), (17.6, 17.6)
    m = Map(384, 384, (start, goal))  # 19.2 m square
    m.room(0.8, 0.8, 18.4, 18.4)
    # The arena: a hexagon round (6.4, 9.6), 4.6 m to its corners, two openings.
    c, r = (6.4, 9.6), 4.6
    corners = [(c[0] + r * math.cos(math.pi / 3 * k), c[1] + r * math.sin(math.pi / 3 * k))
               for k in range(7)]
    for k in range(6):
        m.segment(corners[k], corners[k + 1], 0.15)
    for gap in ((c[0] + r * 0.866, c[1]), (c[0] - r * 0.433, c[1] + r * 0.75)):
        for x, y in m.cells(gap[0] - 0.6, gap[1] - 0.6, gap[0] + 0.6, gap[1] + 0.6):
            if math.hypot((x + 0.5) * RES - gap[0], (y + 0.5) * RES - gap[1]) <= 0.6:
                m.g[y][x] = FREE
    for i in (-1, 0, 1):
        for j in (-1, 0, 1):
            m.disc(c[0] + 1.5 * i, c[1] + 1.5 * j, 0.2)
    # Boxes round the arena, in the west half.
    m.clutter(rng, 1.0, 1.0, 11.8, 4.2, 6, 0.3, 0.7, 0.6)
    m.clutter(rng, 1.0, 15.0, 11.8, 18.2, 6, 0.3, 0.7, 0.6)
    # The wall between the halves, three doors.
    m.block(12.0, 0.8, 12.15, 18.4)
    for y in (3.0, 9.1, 15.2):
        m.clear(12.0, y, 12.15, y + 1.0)
    # East half: a corridor x 12.15-13.8, four rooms east of it, each with a door.
    m.block(13.8, 0.8, 13.95, 18.4)
    for y0, y1 in ((0.8, 5.2), (5.2, 9.6), (9.6, 14.0), (14.0, 18.4)):
        if y1 < 18.4:
            m.block(13.8, y1 - 0.075, 18.4, y1 + 0.075)
        m.clear(13.8, y0 + 1.2, 13.95, y0 + 2.2)
        # A table with four chairs, then boxes.
        tx, ty = 16.4, (y0 + y1) / 2
        m.block(tx - 0.6, ty - 0.4, tx + 0.6, ty + 0.4)
        for dx, dy in ((-0.4, -0.75), (0.4, -0.75), (-0.4, 0.75), (0.4, 0.75)):
            m.block(tx + dx - 0.2, ty + dy - 0.2, tx + dx + 0.2, ty + dy + 0.2)
        m.clutter(rng, 14.1, y0 + 0.2, 18.2, y1 - 0.2, 3, 0.3, 0.6, 0.6)
    m.speckles(rng, 80)
    return m, rng, start, goal


def depot():
    rng = Rng(604)
    start, goal = (1.2, 1.3), (28.3, 13.8)
    m = Map(604, 307, (start, goal))  # 30.2 x 15.35 m
    m.room(0.5, 0.5, 29.7, 14.85)
    # Five rows of shelves (0.9 m deep) with a 2 m cross aisle at x 10-12, columns
    # between the rows.
    for y in (2.6, 5.1, 7.6, 10.1, 12.6):
        m.block(2.0, y - 0.45, 10.0, y + 0.45)
        m.block(12.0, y - 0.45, 19.5, y + 0.45)
    for x in (5.0, 15.0):
        for y in (3.85, 8.85):
            m.block(x - 0.2, y - 0.2, x + 0.2, y + 0.2)
    # The dock: pallets (1.0 x 1.2 m) and boxes.
    m.clutter(rng, 20.5, 0.7, 23.8, 14.6, 10, 1.0, 1.2, 0.7)
    m.clutter(rng, 0.7, 0.7, 19.8, 14.6, 12, 0.3, 0.5, 0.6)
    # The office block: its wall with two doors, a corridor y 6.9-8.4, rooms.
    m.block(24.0, 0.5, 24.15, 14.85)
    for y in (3.0, 11.0):
        m.clear(24.0, y, 24.15, y + 1.2)
    m.clear(24.0, 7.0, 24.15, 8.3)  # the corridor's own door
    m.block(24.15, 6.825, 29.7, 6.975)
    m.block(24.15, 8.325, 29.7, 8.475)
    m.block(26.825, 0.5, 26.975, 6.9)
    m.block(26.825, 8.4, 26.975, 14.85)
    for x0, x1 in ((24.15, 26.9), (26.9, 29.7)):
        m.clear(x0 + 0.8, 6.825, x0 + 1.8, 6.975)  # south room's door
        m.clear(x0 + 0.8, 8.325, x0 + 1.8, 8.475)  # north room's door
        m.block(x0 + 0.7, 3.0, x1 - 0.7, 3.8)  # desks
        m.block(x0 + 0.7, 11.5, x1 - 0.7, 12.3)
        m.clutter(rng, x0 + 0.3, 0.7, x1 - 0.3, 6.7, 2, 0.3, 0.5, 0.6)
        m.clutter(rng, x0 + 0.3, 8.6, x1 - 0.3, 14.6, 2, 0.3, 0.5, 0.6)
    m.speckles(rng, 120)
    return m, rng, start, goal


def scenario(name, m, rng, start, goal):
    w, h = m.w * RES, m.h * RES
    discs = []
    while len(discs) < 10:
        p = (rng.uniform(1.0, w - 1.0), rng.uniform(1.0, h - 1.0))
        if math.hypot(p[0] - start[0], p[1] - start[1]) < 2.5 or not m.free_around(*p, 0.5):
            continue
        speed, angle = rng.uniform(0.3, 0.8), rng.uniform(0.0, 2.0 * math.pi)
        discs.append({"id": len(discs) + 1, "position": [round(p[0], 3), round(p[1], 3)],
                      "radius": 0.25,
                      "velocity": [round(speed * math.cos(angle), 3), round(speed * math.sin(angle), 3)]})
    return {
        "format": "gaplan-scenario/1",
        "name": name,
        "world": {"min": [0.0, 0.0], "max": [w, h], "walls": "bounce"},
        "static_map": name + ".yaml",
        "time_step": 0.05,
        "max_steps": 3000,
        "robot": {"start": list(start), "goal": list(goal), "radius": 0.2, "max_speed": 2.0,
                  "sensor_range": 3.0, "goal_tolerance": 0.05},
        "planner": {"name": "ga", "seed": 1, "params": {}},
        "obstacles": discs,
    }


out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data", "maps")
os.makedirs(out, exist_ok=True)
for name, make, size in (("sandbox", sandbox, "Nav2's TurtleBot3 sandbox"), ("depot", depot, "Nav2's depot")):
    m, rng, start, goal = make()
    if not m.reachable(start, goal, 0.2):
        sys.exit(f"draw_nav2_maps: {name}: no way from {start} to {goal}")
    m.write(out, name, f"gaplan: a stand-in of {size} map's size, scripts/draw_nav2_maps.py")
    with open(os.path.join(out, name + ".json"), "w") as f:
        json.dump(scenario(name, m, rng, start, goal), f, indent=1)
        f.write("\n")
