"""Design constraints shared by the depot configs (configs/warehouse.json and
configs/warehouse-grid.json): what the planner needs from the depot beyond a well-formed file.
Works on the Facts of `couplet check --json --graph` (scenario_facts.py). Standard library only.
"""

import itertools
import math


class ConstraintError(Exception):
    pass


def require(cond, msg):
    if not cond:
        raise ConstraintError(msg)


def the_region(facts, label, ws=None):
    hits = facts.regions_with(label, ws)
    require(len(hits) == 1, f"want exactly one region labelled {label}, found {len(hits)}")
    return hits[0]


def tour_length(g, stops):
    """Cheapest closed walk visiting all stops inside g's partial workspace, off the regions its
    task forbids (the belts)."""
    dist = g.distances
    for s in stops:
        require(s in dist and all(t in dist[s] for t in stops),
                f"{s} cannot reach every stop off the belts")
    first, rest = stops[0], stops[1:]
    best = math.inf
    for perm in itertools.permutations(rest):
        seq = (first,) + perm + (first,)
        best = min(best, sum(dist[a][b] for a, b in zip(seq, seq[1:])))
    return best


def check_depot(checked, pitch, sizes=None, total_regions=None, agents=None, min_borders=3):
    """Asserts the depot constraints on checked Facts; returns figures for reports.

    sizes: {group: wanted partial workspace size} (checked to within 3); total_regions checked
    to within 5; agents: wanted agent count.
    """
    groups = {g.name: g for g in checked.groups}
    require(set(groups) == {"collectors", "belt_t", "belt_m"},
            f"groups are {sorted(groups)}, want collectors, belt_t, belt_m")
    col, bt, bm = groups["collectors"], groups["belt_t"], groups["belt_m"]
    facts = {"groups": {}}
    if total_regions is not None:
        require(abs(len(checked.regions) - total_regions) <= 5,
                f"{len(checked.regions)} regions, want about {total_regions}")
    for g in (col, bt, bm):
        ws = g.members
        if sizes is not None:
            want = sizes[g.name]
            require(abs(len(ws) - want) <= 3, f"{g.name}: {len(ws)} regions, want about {want}")
        require(not g.unreachable, f"{g.name}: partial workspace not connected")
        require("b" in g.avoids, f"{g.name}: its task does not forbid the belts ([] !b)")
        for prop in g.props:
            if prop not in ("o", "o2"):
                require(prop in g.local, f"{g.name}: {prop} does not label its workspace")
        belts = checked.regions_with("b", ws)
        require(belts, f"{g.name}: no belt cell in its workspace")
        for b in belts:
            require(any("b" not in checked.labels[n] for n in checked.adj[b] if n in ws),
                    f"{g.name}: belt cell {b} is not beside one of its aisles")
        for a in g.agents:
            require(not ({"b", "d"} & set(checked.labels[a["start"]])),
                    f"{a['id']} starts on a belt or the door")
    all_starts = [a["start"] for g in checked.groups for a in g.agents]
    require(len(set(all_starts)) == len(all_starts), "two agents share a start region")
    if agents is not None:
        require(len(all_starts) == agents, f"{len(all_starts)} agents, want {agents}")
    require(col.importance > max(bt.importance, bm.importance),
            "collectors must be the most important group")
    for g in (bt, bm):
        require("collectors" in g.inherits, f"{g.name} cannot inherit collectors")

    # Switches are remote to the collectors, the collectors' labels stay out of belt areas.
    require(col.remote == {"o", "o2"}, f"collectors' remote set is {sorted(col.remote)}")
    require(not checked.regions_with("o", col.members) and
            not checked.regions_with("o2", col.members),
            "a switch lies in the collectors' workspace")
    switch_t, switch_m = the_region(checked, "o"), the_region(checked, "o2")
    require(switch_t in bt.members and switch_m in bm.members,
            "o must lie in belt_t's workspace and o2 in belt_m's")
    for g in (bt, bm):
        for prop in ("g", "r", "d"):
            require(not checked.regions_with(prop, g.members), f"{prop} lies in {g.name}")
        require(not g.remote, f"{g.name} has remote propositions {sorted(g.remote)}")

    # Every delivery crosses the door: without d, g and r fall apart (in the collectors'
    # workspace and, so no inheritor can route around it, in the whole depot too).
    g_id, r_id, d_id = (the_region(checked, p, col.members) for p in ("g", "r", "d"))
    require(r_id in checked.reachable(g_id, col.members), "r unreachable from g")
    require(r_id not in checked.reachable(g_id, col.members - {d_id}), "a way from g to r avoids d")
    require(r_id not in checked.reachable(g_id, set(checked.regions) - {d_id}),
            "the depot has a way from g to r that avoids d")

    # Borders between the collectors' and each belt workspace (for the union checked), counting
    # only aisle-to-aisle pairs: a belt cell is never a place to step across.
    facts["borders"] = {}
    for g in (bt, bm):
        pairs = checked.bordering[("collectors", g.name)]["pairs"]
        aisle = [(u, v) for u, v in pairs
                 if "b" not in checked.labels[u] and "b" not in checked.labels[v]]
        require(len(aisle) >= min_borders, f"only {len(aisle)} aisle borders with {g.name}")
        facts["borders"][g.name] = aisle
    require(not (col.members & bt.members) and not (col.members & bm.members) and
            not (bt.members & bm.members), "partial workspaces overlap")

    # Switches: reachable, off the cheapest checkpoint tour by a modest detour.
    for g, switch, stops in ((bt, switch_t, [the_region(checked, f"t{i}") for i in range(1, 7)]),
                             (bm, switch_m, [the_region(checked, f"m{i}") for i in range(1, 7)])):
        base = tour_length(g, stops)
        detour = tour_length(g, stops + [switch]) - base
        require(0 < detour <= 0.4 * base and detour <= 4.0 * pitch,
                f"{switch}: detour {detour} m off a {base} m tour is not modest")
        far = max(g.distances[switch].values())
        facts["groups"][g.name] = {"tour": base, "switch": switch, "detour": detour,
                                   "farthest_to_switch": far, "walk_time": far / g.speed}

    run = checked.run
    walk = max(f["walk_time"] for f in facts["groups"].values())
    require(run["horizon"] >= walk + 2 * run["tick"],
            f"horizon {run['horizon']} s is shorter than the slowest helper walk {walk} s")
    require(run["ultimate_time"] > run["horizon"] + walk, "ultimate_time too short")
    for g in checked.groups:
        steps = pitch / g.speed / run["tick"]
        require(abs(steps - round(steps)) < 1e-9,
                f"tick {run['tick']} does not divide the {g.name} edge time")
    require(d_id in col.distances[g_id] and r_id in col.distances[d_id],
            "r unreachable from g off the belts")
    facts["delivery_cycle"] = 2 * (col.distances[g_id][d_id] + col.distances[d_id][r_id])
    facts["walk_time"] = walk
    return facts
