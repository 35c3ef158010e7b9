#!/usr/bin/env python3
"""Generates configs/warehouse.json, the depot of the paper's Sec. VIII (Fig. 1), on a 1 m grid.

  gen_warehouse.py            print the scenario JSON (configs/warehouse.json is exactly this)
  gen_warehouse.py --stats    also print counts, bordering pairs and tour figures to stderr
  gen_warehouse.py --ascii    print the ASCII picture of the layout instead of the JSON
  gen_warehouse.py --doc      print docs/depot.md (description, picture, figures, parameters)

Every run checks the layout with `couplet check` (build/bin/couplet, or $COUPLET) and against the
constraints the planner relies on, and fails loudly. Standard library only.
"""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import depot_checks  # noqa: E402
import scenario_facts  # noqa: E402

PITCH = 1.0  # metres between neighbouring cell centres
PAPER_SIZES = {"collectors": 38, "belt_t": 17, "belt_m": 30}  # Sec. VIII-E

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
    "couple_weight": 4.0,   # a collaboration costs about a helper's detour: fewer per delivery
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


def check_layout(scn):
    """Checks the scenario with `couplet check` and asserts the depot's design constraints."""
    def fail(msg):
        raise SystemExit(f"gen_warehouse: {msg}")

    try:
        model = scenario_facts.check(scn)
        for w in model.warnings:
            fail(w)
        facts = depot_checks.check_depot(model, PITCH, sizes=PAPER_SIZES, total_regions=108,
                                         agents=14)
    except (scenario_facts.CheckError, depot_checks.ConstraintError) as e:
        fail(f"constraint violated: {e}")
    return model, facts


def stats(model, facts):
    err = sys.stderr
    print(f"regions {len(model.regions)}, edges {model.edge_count}", file=err)
    in_ws = set().union(*(g.members for g in model.groups))
    print(f"regions in no partial workspace: {len(model.regions) - len(in_ws)} (the dock)",
          file=err)
    for g in model.groups:
        belts = len(model.regions_with("b", g.members))
        print(f"{g.name}: {len(g.members)} regions ({belts} belt), {g.edges} edges, "
              f"{len(g.agents)} agents, local {' '.join(sorted(g.local))}, "
              f"remote {' '.join(sorted(g.remote))}", file=err)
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


DOC = """# The depot (`configs/warehouse.json`)

The depot rebuilds the case study of the paper's Sec. VIII (Fig. 1) on a 1 m grid of {n_regions} regions
and {n_edges} edges. Four goods collectors (1.0 m/s, importance 3) work a grey zone of {n_collectors} regions: they
pick up goods at `g`, between the ends of the two m belts, and carry them through the door `d` to
the cargo collection point `r` in the room behind it; `d` is the only way into that room, and
they may cross it only while switches `o` and `o2` (the paper's o and o') are both held
(`[](!d U (o && o2))`). Five belt-t checkers (0.8 m/s, importance 1) patrol checkpoints `t1`–`t6`
on the ring around belt t in a {n_belt_t}-region zone that also holds switch `o`, {spur_t:g} m off the ring; five
belt-m checkers patrol `m1`–`m6` around the two m belts in a {n_belt_m}-region zone, with switch `o2` one
step into the aisle between the belts. Belt cells are regions labelled `b` that every task
forbids (`[] !b`); each zone holds the belt cells beside its own aisles (the collectors' are the
two m belt ends in the hall), and no edge joins two belt cells. The collectors' zone borders each
belt zone at three aisle cells, so a belt agent can step across to inherit a broken collector's
task (both belt groups list `"inherits": ["collectors"]`). The {n_dock} regions of the unloading dock
in the east belong to no group, like the uncoloured regions of the paper's figure.

## Layout

Generated by `scripts/gen_warehouse.py --ascii`; x is the column, y the row (y grows downward, as
in grid maps), and a region's position is `[x, y]` in metres. Unlabelled regions are named
`c<x>_<y>`; labelled ones by their proposition (`g`, `r`, `d`, `o`, `o2`, `t1`…`t6`, `m1`…`m6`).

```text
{picture}```

| group | partial workspace | regions (belt cells) | edges inside | agents (start) |
|---|---|---|---|---|
| `collectors` | tags `collection_room`, `door`, `hall` | {n_collectors} ({b_collectors}) | {e_collectors} | c1 (`r`), c2, c3, c4 |
| `belt_t` | tag `belt_t_area` | {n_belt_t} ({b_belt_t}) | {e_belt_t} | bt1…bt5 on the ring |
| `belt_m` | tag `belt_m_area` | {n_belt_m} ({b_belt_m}) | {e_belt_m} | bm1…bm5 in the aisles |

Bordering pairs (collector region, belt region), aisle to aisle: with `belt_t`
{borders_t}; with `belt_m` {borders_m}.

Figures the generator checks (`--stats`): the cheapest closed tour of `t1`…`t6` is {tour_t:g} m and
visiting `o` as well adds {detour_t:g} m; the tour of `m1`…`m6` is {tour_m:g} m and `o2` adds {detour_m:g} m; no aisle cell of
a belt zone is more than {far:g} m ({walk:g} s at 0.8 m/s) from its switch; a delivery cycle `g`→`d`→`r`→`d`→`g`
is {cycle:g} m.

## Run parameters

| parameter | value | why |
|---|---|---|
| `horizon` (T_H) | {horizon:g} s | covers the slowest helper's walk to a switch ({walk:g} s) plus two ticks of bidding, so a request goes out before the collector has to wait long |
| `ultimate_time` (T_u) | {ultimate_time:g} s | longer than the horizon plus that walk, so a request is re-sent only when help is really overdue |
| `suffix_weight` (α) | {suffix_weight:g} | the suffix cycle repeats forever while the prefix is paid once, so the planner should favour the shortest cycle |
| `help_weight` (β) | {help_weight:g} | in Eq. 1 a metre of detour weighs like a second of waiting; the switch detours ({detour_m:g}–{detour_t:g} m) stay comparable to typical waits |
| `tick` | {tick:g} s | divides both edge times (1 m at 1.0 m/s = 1 s, at 0.8 m/s = 1.25 s), so arrivals fall on ticks |
| `self_loop_weight` | {self_loop_weight:g} | waiting costs time, not distance |
| `couple_weight` | {couple_weight:g} m | a collaboration costs about a helper's detour, so the planner prefers cycles that cross the door only as often as the task needs |

## Related configs

`configs/warehouse-grid.json` puts the same three groups and tasks (two agents each) on the
24 x 16 MovingAI map `configs/maps/depot-grid.map`, written by `scripts/gen_depot_grid.py`: belt
cells are free cells labelled `b` there, walls `@` and pallet racks `T` are blocked, and the
partial workspaces are rectangles in metres. `configs/grid-10k.json` (one group of two agents,
`[]<> a && []<> b && [] !w`) on the 100 x 100 map `configs/maps/open-100.map`, written by
`scripts/gen_open_map.py`, is the planner benchmark's product of about 10,000 regions.
`configs/warehouse-large.json` puts the three groups, the door and the switches (14 agents) on
the 161 x 63 MovingAI-style warehouse `configs/maps/warehouse-large.map` (shelf rows and aisles,
about 6,300 free cells), written by `scripts/gen_warehouse_large.py`; its partial workspaces
exceed the firmware's `kMaxRegions`, so `couplet plan` and `couplet bench plan` plan it on the
host while `couplet build` refuses its images.

Regenerate with `scripts/gen_configs.sh`; `scripts/gen_configs.sh --check` fails if a committed
config differs from what its generator prints.
"""


def doc_text(model, facts):
    in_ws = set().union(*(g.members for g in model.groups))
    fields = {"picture": ascii_picture(), "n_regions": len(model.regions),
              "n_edges": model.edge_count, "n_dock": len(model.regions) - len(in_ws),
              "cycle": facts["delivery_cycle"]}
    for g in model.groups:
        fields[f"n_{g.name}"] = len(g.members)
        fields[f"b_{g.name}"] = len(model.regions_with("b", g.members))
        fields[f"e_{g.name}"] = g.edges
    for key, name in (("t", "belt_t"), ("m", "belt_m")):
        f = facts["groups"][name]
        fields[f"tour_{key}"] = f["tour"]
        fields[f"detour_{key}"] = f["detour"]
        fields[f"borders_{key}"] = ", ".join(f"`{u}–{v}`" for u, v in facts["borders"][name])
    fields["spur_t"] = facts["groups"]["belt_t"]["detour"] / 2
    fields["far"] = max(f["farthest_to_switch"] for f in facts["groups"].values())
    fields["walk"] = max(f["walk_time"] for f in facts["groups"].values())
    fields.update(RUN)
    return DOC.format(**fields)


def main(argv):
    scn = scenario()
    model, facts = check_layout(scn)
    if "--ascii" in argv:
        sys.stdout.write(ascii_picture())
        return 0
    if "--doc" in argv:
        sys.stdout.write(doc_text(model, facts))
        return 0
    text = dumps(scn)
    assert json.loads(text) == scn
    sys.stdout.write(text)
    if "--stats" in argv:
        stats(model, facts)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
