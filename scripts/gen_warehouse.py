#!/usr/bin/env python3
"""Generates configs/warehouse.json, the depot of the paper's Sec. VIII (Fig. 1), on a 1 m grid.

  gen_warehouse.py            print the scenario JSON (configs/warehouse.json is exactly this)
  gen_warehouse.py --stats    also print counts, bordering pairs and tour figures to stderr
  gen_warehouse.py --ascii    print the ASCII picture of the layout instead of the JSON

Every run checks the layout against the constraints the planner relies on and fails loudly.
Standard library only.
"""

import itertools
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenario_lint  # noqa: E402

PITCH = 1.0  # metres between neighbouring cell centres

# One character per 1 m cell; x = column, y = row (y grows downward, as in the picture and in
# MovingAI maps). Region position = [x * PITCH, y * PITCH].
#   #  wall (no region)          .  unloading dock (in no partial workspace)
#   R  collection room floor     D  door between the room and the hall
#   C  goods hall floor          -  end of an m belt reaching into the hall (belt, collectors')
#   T  belt-t aisle              =  belt t
#   M  belt-m aisle              ~  belt m
LAYOUT = [
    "#################",
    "####CCCTTTTT##..#",
    "####CCCT===TTT..#",
    "#RR#CCCTTTTT##..#",
    "#RR#CCC#######..#",
    "#RRDCCCMMMMMM...#",
    "#RR#CC-~~~~~M...#",
    "#RR#CCCMMMMMM...#",
    "####CC-~~~~~M...#",
    "####CCCMMMMMM...#",
    "#################",
]

# char -> (zone tag, partial workspace it belongs to, belt name or None)
CELL_KINDS = {
    "R": ("collection_room", "collectors", None),
    "D": ("door", "collectors", None),
    "C": ("hall", "collectors", None),
    "-": ("hall", "collectors", "belt_m"),
    "T": ("belt_t_area", "belt_t", None),
    "=": ("belt_t_area", "belt_t", "belt_t"),
    "M": ("belt_m_area", "belt_m", None),
    "~": ("belt_m_area", "belt_m", "belt_m"),
    ".": ("dock", None, None),
}

# Labelled cells: (x, y) -> proposition (also the region id).
NAMED = {
    (6, 7): "g",   # goods pick-up, between the two m belt ends
    (1, 4): "r",   # cargo collection point, in the room behind the door
    (3, 5): "d",   # the door: the only way between hall and room
    (13, 2): "o",  # switch o, at the end of a short spur off the t ring
    (11, 7): "o2",  # switch o' (o2), one step into the aisle between the m belts
    (7, 1): "t1", (9, 1): "t2", (11, 1): "t3", (11, 3): "t4", (9, 3): "t5", (7, 3): "t6",
    (7, 5): "m1", (10, 5): "m2", (12, 6): "m3", (12, 8): "m4", (10, 9): "m5", (7, 9): "m6",
}

GROUPS = [
    {
        "name": "collectors",
        "task": "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))",
        "speed": 1.0,
        "importance": 3,
        "inherits": [],
        "color": "#d62728",
        "agents": [("c1", (1, 4)), ("c2", (5, 7)), ("c3", (4, 2)), ("c4", (5, 9))],
    },
    {
        "name": "belt_t",
        "task": "[]<> t1 && []<> t2 && []<> t3 && []<> t4 && []<> t5 && []<> t6 && [] !b",
        "speed": 0.8,
        "importance": 1,
        "inherits": ["collectors"],
        "color": "#e6b800",
        "agents": [("bt1", (8, 1)), ("bt2", (10, 1)), ("bt3", (11, 2)), ("bt4", (10, 3)),
                   ("bt5", (8, 3))],
    },
    {
        "name": "belt_m",
        "task": "[]<> m1 && []<> m2 && []<> m3 && []<> m4 && []<> m5 && []<> m6 && [] !b",
        "speed": 0.8,
        "importance": 1,
        "inherits": ["collectors"],
        "color": "#2ca02c",
        "agents": [("bm1", (8, 5)), ("bm2", (11, 5)), ("bm3", (9, 7)), ("bm4", (11, 9)),
                   ("bm5", (8, 9))],
    },
]

# Run parameters; the reasoning is checked in check_layout() and documented in docs/depot.md.
RUN = {
    "horizon": 12.0,        # >= slowest helper walk to a switch (10 s) plus two bidding ticks
    "ultimate_time": 30.0,  # > horizon + that walk: re-send only when help is really overdue
    "suffix_weight": 10.0,  # the cycle repeats forever, the prefix is paid once
    "help_weight": 1.0,     # a metre of detour weighs like a second of waiting
    "tick": 0.25,           # divides both edge times: 1 m at 1.0 m/s and at 0.8 m/s
    "self_loop_weight": 0.0,
}

DESCRIPTION = (
    "The depot of the paper's case study on a 1 m grid: four goods collectors carry goods from "
    "the pick-up g between the belt ends through door d to the collection point r, and may "
    "cross d only while switch o (belt-t area) and switch o2 (belt-m area) are both held; five "
    "agents patrol checkpoints t1-t6 around belt t and five patrol m1-m6 around the two m "
    "belts. Belt cells are labelled b and must never be entered. The east dock is in no "
    "group's workspace."
)


def cell_id(x, y):
    return NAMED.get((x, y), f"c{x}_{y}")


def build():
    """Returns the cells {(x, y): info} and the edge list [(id, id)]."""
    cells = {}
    width = len(LAYOUT[0])
    for y, row in enumerate(LAYOUT):
        assert len(row) == width, f"layout row {y} has {len(row)} cells, expected {width}"
        for x, ch in enumerate(row):
            if ch == "#":
                continue
            zone, ws, belt = CELL_KINDS[ch]
            labels = []
            if belt:
                labels.append("b")
            if (x, y) in NAMED:
                assert not belt, f"label {NAMED[(x, y)]} placed on a belt cell"
                labels.append(NAMED[(x, y)])
            tags = [zone]
            if belt:
                tags += ["belt", belt]
            cells[(x, y)] = {"id": cell_id(x, y), "ws": ws, "belt": belt, "labels": labels,
                             "tags": tags}
    edges = []
    for (x, y), c in sorted(cells.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        for n in ((x + 1, y), (x, y + 1)):
            if n in cells and not (c["belt"] and cells[n]["belt"]):
                # No belt-to-belt edges: a belt cell is only ever a dead end beside an aisle.
                edges.append((c["id"], cells[n]["id"]))
    return cells, edges


def scenario():
    cells, edges = build()
    ordered = sorted(cells.items(), key=lambda kv: (kv[0][1], kv[0][0]))
    by_pos = {xy: c["id"] for xy, c in cells.items()}
    regions = []
    for (x, y), c in ordered:
        reg = {"id": c["id"], "pos": [x * PITCH, y * PITCH]}
        if c["labels"]:
            reg["labels"] = c["labels"]
        reg["tags"] = c["tags"]
        regions.append(reg)
    zone_tags = {"collectors": ["collection_room", "door", "hall"],
                 "belt_t": ["belt_t_area"], "belt_m": ["belt_m_area"]}
    groups = []
    for g in GROUPS:
        groups.append({
            "name": g["name"],
            "workspace": [{"tag": t} for t in zone_tags[g["name"]]],
            "task": g["task"],
            "speed": g["speed"],
            "importance": g["importance"],
            "inherits": g["inherits"],
            "color": g["color"],
            "agents": [{"id": a, "start": by_pos[xy]} for a, xy in g["agents"]],
        })
    return {
        "name": "depot",
        "description": DESCRIPTION,
        "workspace": {"regions": regions, "edges": [list(e) for e in edges]},
        "groups": groups,
        "run": RUN,
    }


def dumps(scn):
    """JSON with one region, agent, group field or run parameter per line, edges four a line."""
    d = lambda v: json.dumps(v, ensure_ascii=False)
    out = ["{", f'  "name": {d(scn["name"])},', f'  "description": {d(scn["description"])},',
           '  "workspace": {', '    "regions": [']
    regs = scn["workspace"]["regions"]
    out += [f"      {d(r)}" + ("," if i + 1 < len(regs) else "") for i, r in enumerate(regs)]
    out.append("    ],")
    out.append('    "edges": [')
    edges = scn["workspace"]["edges"]
    lines = [", ".join(d(e) for e in edges[i:i + 4]) for i in range(0, len(edges), 4)]
    out += [f"      {ln}" + ("," if i + 1 < len(lines) else "") for i, ln in enumerate(lines)]
    out += ["    ]", "  },", '  "groups": [']
    for gi, g in enumerate(scn["groups"]):
        out.append("    {")
        keys = [k for k in g if k != "agents"]
        for k in keys:
            out.append(f"      {d(k)}: {d(g[k])},")
        out.append('      "agents": [')
        ags = g["agents"]
        out += [f"        {d(a)}" + ("," if i + 1 < len(ags) else "") for i, a in enumerate(ags)]
        out.append("      ]")
        out.append("    }" + ("," if gi + 1 < len(scn["groups"]) else ""))
    out.append("  ],")
    out.append('  "run": {')
    run = list(scn["run"].items())
    out += [f"    {d(k)}: {d(v)}" + ("," if i + 1 < len(run) else "") for i, (k, v) in enumerate(run)]
    out += ["  }", "}"]
    return "\n".join(out) + "\n"


def require(cond, msg):
    if not cond:
        raise SystemExit(f"gen_warehouse: constraint violated: {msg}")


def tour_length(model, ws, stops):
    """Cheapest closed walk visiting all stops, never passing through a belt cell."""
    floor = {r for r in ws if "b" not in model.labels_of(r)}
    dist = {s: model.distances(s, floor) for s in stops}
    for s in stops:
        require(all(t in dist[s] for t in stops), f"{s} cannot reach every stop off the belts")
    first, rest = stops[0], stops[1:]
    best = math.inf
    for perm in itertools.permutations(rest):
        seq = (first,) + perm + (first,)
        best = min(best, sum(dist[a][b] for a, b in zip(seq, seq[1:])))
    return best


def check_layout(scn):
    """Asserts the depot's design constraints on top of the format checks."""
    model = scenario_lint.lint(scn, os.path.dirname(os.path.abspath(__file__)),
                               warn=lambda m: require(False, m))
    groups = {g["name"]: g for g in model.groups}
    col, bt, bm = groups["collectors"], groups["belt_t"], groups["belt_m"]
    facts = {"groups": {}}
    require(abs(len(model.regions) - 108) <= 5, f"{len(model.regions)} regions, want about 108")
    for g, want in ((col, 38), (bt, 17), (bm, 30)):
        ws = g["ws"]
        require(abs(len(ws) - want) <= 3, f"{g['name']}: {len(ws)} regions, want about {want}")
        require(len(model.components(ws)) == 1, f"{g['name']}: partial workspace not connected")
        for prop in g["props"]:
            if prop not in ("o", "o2"):
                require(prop in g["local"], f"{g['name']}: {prop} does not label its workspace")
        belts = model.regions_with("b", ws)
        require(belts, f"{g['name']}: no belt cell in its workspace")
        for b in belts:
            require(any("b" not in model.labels_of(n) for n in model.adj[b] if n in ws),
                    f"{g['name']}: belt cell {b} is not beside one of its aisles")
        starts = [a["start"] for a in g["agents"]]
        for s in starts:
            require(not ({"b", "d"} & set(model.labels_of(s))), f"start {s} on a belt or door")
    all_starts = [a["start"] for g in model.groups for a in g["agents"]]
    require(len(set(all_starts)) == len(all_starts), "two agents share a start region")
    require(len(all_starts) == 14, f"{len(all_starts)} agents, want 14")

    # Switches are remote to the collectors, the collectors' labels stay out of belt areas.
    require(col["remote"] == {"o", "o2"}, f"collectors' remote set is {sorted(col['remote'])}")
    require(not model.regions_with("o", col["ws"]) and not model.regions_with("o2", col["ws"]),
            "a switch lies in the collectors' workspace")
    require(model.regions_with("o", bt["ws"]) and model.regions_with("o2", bm["ws"]),
            "o must lie in belt_t's workspace and o2 in belt_m's")
    for g in (bt, bm):
        for prop in ("g", "r", "d"):
            require(not model.regions_with(prop, g["ws"]), f"{prop} lies in {g['name']}")
        require(not g["remote"], f"{g['name']} has remote propositions {sorted(g['remote'])}")

    # Every delivery crosses the door: without d, g and r fall apart (in the collectors'
    # workspace and, so no inheritor can route around it, in the whole depot too).
    g_id, r_id, d_id = "g", "r", "d"
    require(r_id in model.reachable(g_id, col["ws"]), "r unreachable from g")
    require(r_id not in model.reachable(g_id, col["ws"] - {d_id}), "a way from g to r avoids d")
    require(r_id not in model.reachable(g_id, set(model.index) - {d_id}),
            "the depot has a way from g to r that avoids d")

    # Borders between the collectors' and each belt workspace (for the union model), counting
    # only aisle-to-aisle pairs: a belt cell is never a place to step across.
    facts["borders"] = {}
    for g in (bt, bm):
        pairs = model.borders(col["ws"], g["ws"])
        aisle = [(u, v) for u, v in pairs
                 if "b" not in model.labels_of(u) and "b" not in model.labels_of(v)]
        require(len(aisle) >= 3, f"only {len(aisle)} aisle borders with {g['name']}")
        facts["borders"][g["name"]] = aisle
    require(not (col["ws"] & bt["ws"]) and not (col["ws"] & bm["ws"]) and
            not (bt["ws"] & bm["ws"]), "partial workspaces overlap")

    # Switches: reachable, off the cheapest checkpoint tour by a modest detour.
    for g, switch, stops in ((bt, "o", [f"t{i}" for i in range(1, 7)]),
                             (bm, "o2", [f"m{i}" for i in range(1, 7)])):
        base = tour_length(model, g["ws"], stops)
        with_switch = tour_length(model, g["ws"], stops + [switch])
        detour = with_switch - base
        require(0 < detour <= 0.4 * base and detour <= 4.0 * PITCH,
                f"{switch}: detour {detour} m off a {base} m tour is not modest")
        floor = {r for r in g["ws"] if "b" not in model.labels_of(r)}
        far = max(model.distances(switch, floor).values())
        facts["groups"][g["name"]] = {"tour": base, "switch": switch, "detour": detour,
                                      "farthest_to_switch": far,
                                      "walk_time": far / g["speed"]}
    walk = max(f["walk_time"] for f in facts["groups"].values())
    require(RUN["horizon"] >= walk + 2 * RUN["tick"],
            f"horizon {RUN['horizon']} s is shorter than the slowest helper walk {walk} s")
    require(RUN["ultimate_time"] > RUN["horizon"] + walk, "ultimate_time too short")
    for g in GROUPS:
        edge_time = PITCH / g["speed"]
        require(abs(edge_time / RUN["tick"] - round(edge_time / RUN["tick"])) < 1e-9,
                f"tick {RUN['tick']} does not divide the {g['name']} edge time {edge_time}")
    floor_c = {r for r in col["ws"] if "b" not in model.labels_of(r)}
    cycle = 2 * (model.distances(g_id, floor_c)[d_id] + model.distances(d_id, floor_c)[r_id])
    facts["delivery_cycle"] = cycle
    return model, facts


def stats(model, facts):
    err = sys.stderr
    print(f"regions {len(model.regions)}, edges {len(model.edges)}", file=err)
    in_ws = set().union(*(g["ws"] for g in model.groups))
    print(f"regions in no partial workspace: {len(model.index) - len(in_ws)} (the dock)",
          file=err)
    for g in model.groups:
        ws = g["ws"]
        belts = len(model.regions_with("b", ws))
        print(f"{g['name']}: {len(ws)} regions ({belts} belt), "
              f"{len(model.induced_edges(ws))} edges, {len(g['agents'])} agents, "
              f"local {' '.join(sorted(g['local']))}, remote {' '.join(sorted(g['remote']))}",
              file=err)
    for name, pairs in facts["borders"].items():
        print(f"borders collectors/{name}: " + ", ".join(f"{u}-{v}" for u, v in pairs),
              file=err)
    for name, f in facts["groups"].items():
        print(f"{name}: checkpoint tour {f['tour']:g} m, switch {f['switch']} detour "
              f"{f['detour']:g} m, farthest aisle cell {f['farthest_to_switch']:g} m from it "
              f"({f['walk_time']:g} s)", file=err)
    print(f"collectors: delivery cycle g-d-r-d-g {facts['delivery_cycle']:g} m", file=err)


def ascii_picture():
    cells, _ = build()
    token = {"collectors": "c", "belt_t": "t", "belt_m": "m", None: "."}
    lines = ["     " + " ".join(f"{x:>2}" for x in range(len(LAYOUT[0])))]
    for y, row in enumerate(LAYOUT):
        toks = []
        for x, ch in enumerate(row):
            c = cells.get((x, y))
            if c is None:
                toks.append("##")
            elif (x, y) in NAMED:
                toks.append(f"{NAMED[(x, y)]:>2}")
            elif c["belt"]:
                toks.append("==")
            else:
                toks.append(f" {token[c['ws']]}")
        lines.append(f"  {y:>2} " + " ".join(toks))
    lines.append("")
    lines.append("  c collectors' floor   t belt-t aisle   m belt-m aisle   . dock (no group)")
    lines.append("  == belt cell (label b)   ## wall   labelled cells show their proposition")
    return "\n".join(lines) + "\n"


def main(argv):
    scn = scenario()
    model, facts = check_layout(scn)
    if "--ascii" in argv:
        sys.stdout.write(ascii_picture())
        return 0
    text = dumps(scn)
    assert json.loads(text) == scn
    sys.stdout.write(text)
    if "--stats" in argv:
        stats(model, facts)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
