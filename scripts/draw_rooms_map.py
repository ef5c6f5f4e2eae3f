#!/usr/bin/env python3
"""Draws data/maps/rooms.pgm and rooms.yaml, the floor plan of the `rooms` suite
(src/suite/rooms.cpp holds its start and goals): a map_server map, 20 x 12 m at
0.05 m, free 254, occupied 0.

  hall x 0-8, the start at its west end (1.2, 6); in the hall a U-shaped dead end
  (x 4-6.15, y 4.5-7.5) open towards the start, right in the line to the door;
  a wall at x = 8 with one door (y 5.5-6.5) behind the U; a corridor y 5-7 east to
  x = 20; three rooms north of it and three south, each with a 1 m door; a table in
  the middle north room and a cupboard in the east south room.

Usage: scripts/draw_rooms_map.py [OUT_DIR]   (default data/maps)"""
import os
import sys

RES = 0.05
W, H = 400, 240  # 20 x 12 m
T = 0.15  # wall thickness

grid = [[0] * W for _ in range(H)]  # 1: occupied; row 0 at the bottom (y up)


def paint(x0, y0, x1, y1, value):
    """Sets the cells whose centres are in [x0, x1] x [y0, y1] (metres) to value."""
    for y in range(H):
        cy = (y + 0.5) * RES
        if not (y0 <= cy <= y1):
            continue
        for x in range(W):
            cx = (x + 0.5) * RES
            if x0 <= cx <= x1:
                grid[y][x] = value


def block(x0, y0, x1, y1):
    paint(x0, y0, x1, y1, 1)


def clear(x0, y0, x1, y1):
    paint(x0, y0, x1, y1, 0)


# Outer walls.
block(0, 0, 20, T)
block(0, 12 - T, 20, 12)
block(0, 0, T, 12)
block(20 - T, 0, 20, 12)
# The hall's east wall with its door behind the U.
block(8, 0, 8 + T, 12)
clear(8, 5.5, 8 + T, 6.5)
# The U: back at x = 6, arms along y = 4.5 and 7.5, open to the west (the start).
block(6, 4.5, 6 + T, 7.5)
block(4, 4.5, 6 + T, 4.5 + T)
block(4, 7.5 - T, 6 + T, 7.5)
# The corridor's walls, y = 5 and 7, with the rooms' doors.
block(8, 5 - T, 20, 5)
block(8, 7, 20, 7 + T)
for x0 in (9.5, 13.5, 17.5):
    clear(x0, 7, x0 + 1, 7 + T)
for x0 in (10.5, 14.5, 18.5):
    clear(x0, 5 - T, x0 + 1, 5)
# Walls between the rooms.
for x in (12, 16):
    block(x, 7, x + T, 12)
    block(x, 0, x + T, 5)
# Furniture.
block(13, 9.5, 14.5, 10.5)
block(17, 1.5, 18, 3)

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data", "maps")
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "rooms.pgm"), "wb") as f:
    f.write(b"P5\n# gaplan rooms suite: scripts/draw_rooms_map.py\n%d %d\n255\n" % (W, H))
    for y in reversed(range(H)):  # the image's first row is the map's top
        f.write(bytes(0 if grid[y][x] else 254 for x in range(W)))
with open(os.path.join(out, "rooms.yaml"), "w") as f:
    f.write("image: rooms.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
