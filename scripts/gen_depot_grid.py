#!/usr/bin/env python3
"""Generates the grid-map depot: configs/maps/depot-grid.map (MovingAI format) and
configs/warehouse-grid.json (the three depot groups on that map, 2 agents each).

  gen_depot_grid.py map          print the map
  gen_depot_grid.py config       print the scenario JSON
  gen_depot_grid.py ... --stats  also print counts, bordering pairs and tour figures to stderr

Both outputs are checked together (`couplet check` loads the scenario with the map) on every run.
Standard library only.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import depot_checks  # noqa: E402
import scenario_facts  # noqa: E402

CELL = 1.0  # metres per cell

# Design grid, 24 x 16. '@' wall, 'T' pallet rack (blocked), '.' floor, '=' belt. Belt cells are
# FREE in the map (a blocked cell cannot carry a label) and get the label b from the scenario, so
# `[] !b` keeps every agent off them. Zones: room with r (cols 1-4), door (row 8, col 5), goods
# hall (cols 6-10), belt-t ring around a 2 x 5 belt (rows 2-5), belt-m aisles around two belts
# whose west ends reach into the hall (rows 8-12).
DESIGN = [
    "@@@@@@@@@@@@@@@@@@@@@@@@",
    "@@@@@@.....@@@@@@@@@@@@@",
    "@@@@@@............@@@@@@",
    "@@@@@@......=====...@@@@",
    "@....@......=====.@@@@@@",
    "@....@............@@@@@@",
    "@.T..@..T..TTTTTTTT@@@@@",
    "@....@.....TTTTTTTT@@@@@",
    "@..................@@@@@",
    "@....@....========.@@@@@",
    "@..T.@.............@@@@@",
    "@....@....========.@@@@@",
    "@@@@@@.............@@@@@",
    "@@@@@@..T..@@@@@@@@@@@@@",
    "@@@@@@.....@@@@@@@@@@@@@",
    "@@@@@@@@@@@@@@@@@@@@@@@@",
]

# Labelled cells, (row, col) as in the scenario's "cell" labels.
NAMED = {
    (10, 10): "g",  # goods pick-up, between the two m belt ends
    (5, 1): "r",    # cargo collection point, in the room behind the door
    (8, 5): "d",    # the door, the only way into the room
    (3, 19): "o",   # switch o, 2 m off the t ring
    (10, 17): "o2",  # switch o', one step into the aisle between the m belts
    (2, 11): "t1", (2, 14): "t2", (2, 17): "t3", (5, 17): "t4", (5, 14): "t5", (5, 11): "t6",
    (8, 11): "m1", (8, 15): "m2", (9, 18): "m3", (11, 18): "m4", (12, 15): "m5", (12, 11): "m6",
}

# Partial workspaces as rectangles in metres (cell centres at col + 0.5, row + 0.5).
ZONES = {
    "collectors": [1.0, 1.0, 11.0, 15.0],  # room, door and hall: columns 1-10
    "belt_t": [11.0, 1.0, 21.0, 7.0],      # columns 11-20, rows 1-6
    "belt_m": [11.0, 8.0, 20.0, 13.0],     # columns 11-19, rows 8-12
}

GROUPS = [
    ("collectors", "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))", 1.0, 3, [],
     "#d62728", [("c1", (5, 1)), ("c2", (12, 7))]),
    ("belt_t", "[]<> t1 && []<> t2 && []<> t3 && []<> t4 && []<> t5 && []<> t6 && [] !b", 0.8,
     1, ["collectors"], "#e6b800", [("bt1", (2, 12)), ("bt2", (5, 16))]),
    ("belt_m", "[]<> m1 && []<> m2 && []<> m3 && []<> m4 && []<> m5 && []<> m6 && [] !b", 0.8,
     1, ["collectors"], "#2ca02c", [("bm1", (8, 12)), ("bm2", (12, 16))]),
]

RUN = {
    "horizon": 15.0,        # >= slowest helper walk to a switch (13.75 s) plus two ticks
    "ultimate_time": 30.0,  # > horizon + that walk
    "suffix_weight": 10.0,  # the cycle repeats forever, the prefix is paid once
    "help_weight": 1.0,     # a metre of detour weighs like a second of waiting
    "tick": 0.25,           # divides 1 m at 1.0 m/s and at 0.8 m/s
    "self_loop_weight": 0.0,
}

DESCRIPTION = (
    "The depot of configs/warehouse.json on a 24 x 16 MovingAI grid map: the same three groups "
    "and tasks with two agents each. Belt cells are free cells labelled b; walls and pallet "
    "racks are blocked."
)

MAP_NAME = "maps/depot-grid.map"


def map_text():
    rows = ["".join("." if ch == "=" else ch for ch in row) for row in DESIGN]
    return f"type octile\nheight {len(rows)}\nwidth {len(rows[0])}\nmap\n" + "\n".join(rows) + "\n"


def belt_rects():
    """Maximal horizontal runs of belt cells, as [row0, col0, row1, col1] rectangles; runs
    with the same columns in consecutive rows merge into one rectangle."""
    runs = []
    for r, row in enumerate(DESIGN):
        c = 0
        while c < len(row):
            if row[c] == "=":
                c0 = c
                while c < len(row) and row[c] == "=":
                    c += 1
                runs.append([r, c0, r, c - 1])
            else:
                c += 1
    merged = []
    for run in runs:
        last = merged[-1] if merged else None
        if last and last[2] + 1 == run[0] and last[1] == run[1] and last[3] == run[3]:
            last[2] = run[2]
        else:
            merged.append(list(run))
    return merged


def scenario():
    labels = [{"rect": rect, "labels": ["b"]} for rect in belt_rects()]
    labels += [{"cell": [r, c], "labels": [name]} for (r, c), name in NAMED.items()]
    groups = scenario_facts.zone_groups(GROUPS, ZONES)
    return {
        "name": "depot-grid",
        "description": DESCRIPTION,
        "workspace": {"map": MAP_NAME, "connectivity": 4, "cell_size": CELL, "labels": labels},
        "groups": groups,
        "run": RUN,
    }


def check(scn):
    """Checks the scenario and its map with `couplet check` and asserts the depot constraints."""
    def fail(msg):
        raise SystemExit(f"gen_depot_grid: {msg}")

    try:
        model = scenario_facts.check(scn, {MAP_NAME: map_text()})
        for w in model.warnings:
            fail(w)
        facts = depot_checks.check_depot(model, CELL, agents=6)
    except (scenario_facts.CheckError, depot_checks.ConstraintError) as e:
        fail(f"constraint violated: {e}")
    return model, facts


def stats(model, facts):
    err = sys.stderr
    print(f"regions {len(model.regions)}, edges {model.edge_count}", file=err)
    for g in model.groups:
        ws = g.members
        print(f"{g.name}: {len(ws)} regions ({len(model.regions_with('b', ws))} belt), "
              f"{g.edges} edges, {len(g.agents)} agents", file=err)
    for name, pairs in facts["borders"].items():
        print(f"borders collectors/{name}: " + ", ".join(f"{u}-{v}" for u, v in pairs),
              file=err)
    for name, f in facts["groups"].items():
        print(f"{name}: checkpoint tour {f['tour']:g} m, switch {f['switch']} detour "
              f"{f['detour']:g} m, farthest aisle cell {f['farthest_to_switch']:g} m "
              f"({f['walk_time']:g} s)", file=err)
    print(f"collectors: delivery cycle {facts['delivery_cycle']:g} m", file=err)


def main(argv):
    for row in DESIGN:
        assert len(row) == len(DESIGN[0]), "ragged design row"
    return scenario_facts.generator_main(argv, __doc__, scenario, check, map_text,
                                         lambda checked: stats(*checked))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
