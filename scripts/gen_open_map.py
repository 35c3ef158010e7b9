#!/usr/bin/env python3
"""Generates configs/maps/open-100.map (a 100 x 100 floor with a few walls, about 10,000 free
cells) and configs/grid-10k.json (one group of two agents on it) for the planner benchmark.

  gen_open_map.py map          print the map
  gen_open_map.py config       print the scenario JSON
  gen_open_map.py ... --stats  also print counts to stderr

Standard library only; the layout is fixed (no randomness), so the output never changes.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenario_facts  # noqa: E402

SIZE = 100
MAP_NAME = "maps/open-100.map"

# Blocked shapes as (char, row0, col0, row1, col1), inclusive. Two long walls make the way from
# a (north-west) to b (south-east) a serpentine; a short wall and a clump of trees break up the
# middle band.
OBSTACLES = [
    ("@", 33, 0, 33, 84),    # gap in columns 85-99
    ("@", 66, 15, 66, 99),   # gap in columns 0-14
    ("@", 40, 50, 59, 50),   # free above and below it
    ("T", 80, 70, 84, 74),
]

# Labelled cells and rectangles ([row, col] / [row0, col0, row1, col1]).
LABELS = [
    {"cell": [5, 5], "labels": ["a"]},
    {"cell": [94, 94], "labels": ["b"]},
    {"rect": [45, 20, 54, 29], "labels": ["w"]},  # wet floor patches the agents must avoid
    {"rect": [75, 40, 79, 59], "labels": ["w"]},
]

GROUP = {
    "name": "rovers",
    "workspace": [{"all": True}],
    "task": "[]<> a && []<> b && [] !w",
    "speed": 1.0,
    "importance": 1,
    "inherits": [],
    "color": "#1f77b4",
    "agents": [{"id": "v1", "start": "r2c2"}, {"id": "v2", "start": "r97c2"}],
}

RUN = {"horizon": 30.0, "ultimate_time": 60.0, "suffix_weight": 10.0, "help_weight": 1.0,
       "tick": 0.5, "self_loop_weight": 0.0}


def grid():
    rows = [["."] * SIZE for _ in range(SIZE)]
    for ch, r0, c0, r1, c1 in OBSTACLES:
        for r in range(r0, r1 + 1):
            for c in range(c0, c1 + 1):
                rows[r][c] = ch
    return ["".join(row) for row in rows]


def map_text():
    rows = grid()
    return f"type octile\nheight {SIZE}\nwidth {SIZE}\nmap\n" + "\n".join(rows) + "\n"


def scenario():
    return {
        "name": "grid-10k",
        "description": ("A 100 x 100 open floor with two long walls, a short one and a clump of "
                        "trees: two agents visit a and b forever and never step on wet floor w."),
        "workspace": {"map": MAP_NAME, "connectivity": 4, "labels": LABELS},
        "groups": [GROUP],
        "run": RUN,
    }


def check(scn):
    def fail(msg):
        raise SystemExit(f"gen_open_map: {msg}")

    try:
        model = scenario_facts.check(scn, {MAP_NAME: map_text()})
    except scenario_facts.CheckError as e:
        fail(str(e))
    for w in model.warnings:
        fail(w)
    n = len(model.regions)
    if not 9500 <= n <= 10000:
        fail(f"{n} free cells, want about 10,000")
    a, b = model.regions_with("a"), model.regions_with("b")
    if len(a) != 1 or len(b) != 1:
        fail("want exactly one a and one b cell")
    group = model.groups[0]
    if "w" not in group.avoids:
        fail("the task does not forbid w ([] !w)")
    for agent in group.agents:
        reach = group.distances[agent["start"]]  # off the w cells the task forbids
        if a[0] not in reach or b[0] not in reach:
            fail(f"{agent['id']} cannot reach a and b without crossing w")
    return model


def stats(model):
    a, b = model.regions_with("a")[0], model.regions_with("b")[0]
    print(f"regions {len(model.regions)}, edges {model.edge_count}, "
          f"w cells {len(model.regions_with('w'))}, "
          f"a-b distance off w {model.groups[0].distances[a][b]:g} m", file=sys.stderr)


def main(argv):
    return scenario_facts.generator_main(argv, __doc__, scenario, check, map_text, stats)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
