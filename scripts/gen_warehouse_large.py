#!/usr/bin/env python3
"""Generates the large warehouse: configs/maps/warehouse-large.map (MovingAI format, 161 x 63
like the standard MovingAI warehouse maps, shelf rows and aisles, about 6,300 free cells) and
configs/warehouse-large.json (the depot's three groups and coupled door on it, 14 agents).

  gen_warehouse_large.py map          print the map
  gen_warehouse_large.py config       print the scenario JSON
  gen_warehouse_large.py ... --stats  also print counts and bordering pairs to stderr

Both outputs are checked together (`couplet check` loads the scenario with the map) on every run.
Standard library only; the layout is fixed (no randomness), so the output never changes.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenario_facts  # noqa: E402

WIDTH, HEIGHT = 161, 63
CELL = 1.0  # metres per cell
MAP_NAME = "maps/warehouse-large.map"

# Shelves: blocked runs SHELF_LEN cells long, one row deep, in every other row from SHELF_ROWS[0]
# to SHELF_ROWS[1]; SHELF_COUNT of them per row from column SHELF_COL0, SHELF_PITCH apart (two
# free columns between neighbours form the cross aisles). Row 1-2 and 60-61 are the main aisles.
SHELF_LEN, SHELF_PITCH, SHELF_COUNT, SHELF_COL0 = 10, 12, 10, 22
SHELF_ROWS = (3, 59)
# West of the shelves: a wall at column 9 closes the collection room (columns 1-8, rows
# ROOM_ROWS) off the hall (columns 10-20); the door is its only way in. The rest of columns 1-9
# is blocked.
WALL_COL = 9
ROOM_ROWS = (24, 38)
DOOR = (31, WALL_COL)

NAMED = {
    (31, 2): "r",     # cargo collection point, at the back of the room
    DOOR: "d",        # the door
    (30, 32): "g",    # goods pick-up, at the east end of the first shelf column
    (8, 36): "o",     # switch o, in the belt-t checkers' aisles, 3 m past the collectors' border
    (50, 36): "o2",   # switch o', the same in the belt-m checkers' aisles
    (2, 44): "t1", (2, 80): "t2", (14, 69): "t3", (28, 80): "t4", (28, 44): "t5", (16, 45): "t6",
    (32, 44): "m1", (32, 80): "m2", (44, 69): "m3", (60, 80): "m4", (60, 44): "m5", (46, 45): "m6",
}

# Partial workspaces as rectangles in metres (cell centres at col + 0.5, row + 0.5): the
# collectors have the room, the hall and the first shelf column; the checkers split the next
# four shelf columns north and south of row 31. Columns 82-159 belong to no group.
ZONES = {
    "collectors": [1.0, 1.0, 34.0, 62.0],   # columns 1-33
    "belt_t": [34.0, 1.0, 82.0, 31.0],      # columns 34-81, rows 1-30
    "belt_m": [34.0, 31.0, 82.0, 62.0],     # columns 34-81, rows 31-61
}

GROUPS = [
    ("collectors", "[]<> g && [](g -> <> r) && [](!d U (o && o2))", 1.0, 3, [], "#d62728",
     [("c1", (31, 5)), ("c2", (12, 15)), ("c3", (50, 15)), ("c4", (60, 28))]),
    ("belt_t", "[]<> t1 && []<> t2 && []<> t3 && []<> t4 && []<> t5 && []<> t6", 0.8, 1,
     ["collectors"], "#e6b800",
     [("bt1", (1, 40)), ("bt2", (10, 57)), ("bt3", (20, 69)), ("bt4", (30, 75)),
      ("bt5", (6, 81))]),
    ("belt_m", "[]<> m1 && []<> m2 && []<> m3 && []<> m4 && []<> m5 && []<> m6", 0.8, 1,
     ["collectors"], "#2ca02c",
     [("bm1", (31, 45)), ("bm2", (40, 57)), ("bm3", (50, 69)), ("bm4", (61, 75)),
      ("bm5", (36, 81))]),
]

RUN = {
    "horizon": 60.0,         # >= a checker's walk (0.8 m/s) to its switch from most aisle cells
    "ultimate_time": 120.0,  # > horizon + that walk
    "suffix_weight": 10.0,   # the cycle repeats forever, the prefix is paid once
    "help_weight": 1.0,      # a metre of detour weighs like a second of waiting
    "tick": 0.25,            # divides 1 m at 1.0 m/s and at 0.8 m/s
    "self_loop_weight": 0.0,
}

DESCRIPTION = (
    "The depot's three groups on a 161 x 63 MovingAI-style warehouse: ten columns of shelf rows "
    "(10 m shelves, 2 m cross aisles), a hall to the west and a collection room behind a door. "
    "Collectors fetch goods at g and bring them through the door d to r, which needs switches o "
    "and o2 held by the belt-t and belt-m checkers; the east of the map belongs to no group."
)


def grid():
    rows = [["."] * WIDTH for _ in range(HEIGHT)]
    for r in range(HEIGHT):
        for c in range(WIDTH):
            if r in (0, HEIGHT - 1) or c in (0, WIDTH - 1):
                rows[r][c] = "@"
    for r in range(1, HEIGHT - 1):
        for c in range(1, WALL_COL + 1):
            in_room = c < WALL_COL and ROOM_ROWS[0] <= r <= ROOM_ROWS[1]
            if not in_room and (r, c) != DOOR:
                rows[r][c] = "@"
    for r in range(SHELF_ROWS[0], SHELF_ROWS[1] + 1, 2):
        for k in range(SHELF_COUNT):
            c0 = SHELF_COL0 + k * SHELF_PITCH
            for c in range(c0, c0 + SHELF_LEN):
                rows[r][c] = "T"
    return ["".join(row) for row in rows]


def map_text():
    rows = grid()
    return f"type octile\nheight {HEIGHT}\nwidth {WIDTH}\nmap\n" + "\n".join(rows) + "\n"


def scenario():
    labels = [{"cell": [r, c], "labels": [name]} for (r, c), name in NAMED.items()]
    groups = scenario_facts.zone_groups(GROUPS, ZONES)
    return {
        "name": "warehouse-large",
        "description": DESCRIPTION,
        "workspace": {"map": MAP_NAME, "connectivity": 4, "cell_size": CELL, "labels": labels},
        "groups": groups,
        "run": RUN,
    }


def borders(model, a, b):
    """Bordering region pairs (u in group a, v in group b)."""
    return sorted((u, v) for u in a.members for v in model.adj[u] if v in b.members)


def check(scn):
    """Checks the scenario and its map with `couplet check` and asserts the layout's intent."""
    def fail(msg):
        raise SystemExit(f"gen_warehouse_large: {msg}")

    try:
        model = scenario_facts.check(scn, {MAP_NAME: map_text()})
    except scenario_facts.CheckError as e:
        fail(str(e))
    for w in model.warnings:
        fail(w)
    if len(model.regions) < 5000:
        fail(f"{len(model.regions)} free cells, want at least 5,000")
    groups = {g.name: g for g in model.groups}
    for (r, c), name in NAMED.items():
        if len(model.regions_with(name)) != 1:
            fail(f"want exactly one region labelled {name}")
    for g in model.groups:
        if g.unreachable:
            fail(f"{g.name}: partial workspace not connected")
        stops = [model.regions_with(n)[0] for n in NAMED.values()
                 if model.regions_with(n)[0] in g.members]
        for agent in g.agents:
            reach = g.distances[agent["start"]]
            for s in stops:
                if s not in reach:
                    fail(f"{agent['id']} cannot reach {s}")
    col = groups["collectors"]
    for name in ("belt_t", "belt_m"):
        if len(borders(model, col, groups[name])) < 3:
            fail(f"collectors and {name} share fewer than 3 bordering pairs")
    door = model.regions_with("d")[0]
    room = model.regions_with("r")[0]
    if model.regions_with("g")[0] in model.reachable(room, col.members - {door}):
        fail("the door is not the only way into the room")
    return model


def stats(model):
    err = sys.stderr
    print(f"regions {len(model.regions)}, edges {model.edge_count}", file=err)
    groups = {g.name: g for g in model.groups}
    for g in model.groups:
        print(f"{g.name}: {len(g.members)} regions, {g.edges} edges, {len(g.agents)} agents",
              file=err)
    for name in ("belt_t", "belt_m"):
        print(f"borders collectors/{name}: "
              f"{len(borders(model, groups['collectors'], groups[name]))} pairs", file=err)


def main(argv):
    return scenario_facts.generator_main(argv, __doc__, scenario, check, map_text, stats)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
