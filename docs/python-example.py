#!/usr/bin/env python3
"""couplet from Python, notebook style: plan the depot, look at the plans, run and verify it.

    PYTHONPATH=build/python /usr/bin/python3 docs/python-example.py [SCENARIO]

Draws the regions and every agent's plan into depot-plans.png when matplotlib is installed
(python3-matplotlib), else prints the paths only. See docs/python.md.
"""

import sys
import tempfile

import couplet

scenario_path = sys.argv[1] if len(sys.argv) > 1 else "configs/warehouse.json"

# %% The scenario: regions, labels, groups and their tasks.
scenario = couplet.load_scenario(scenario_path)
print(scenario)
for label, regions in sorted(scenario.labels.items()):
    print(f"  {label}: {', '.join(regions)}")

# %% What a task becomes: the Büchi automaton of the first group's task.
automaton = couplet.translate(scenario.groups[0].task)
print(automaton)

# %% Every agent's initial plan: prefix to an accepting state, then the suffix cycle; [req ...]
# marks where the agent asks other groups for help (a couple-edge).
def marks(steps):
    return " → ".join(s.region + (f"[req {','.join(s.req)}]" if s.req else "") for s in steps)


plans = couplet.plan(scenario_path)
for p in plans:
    if not p.found:
        print(f"{p.agent}: no plan: {p.why}")
        continue
    print(f"{p.agent} ({p.group}): cost {p.prefix_cost:g} + {p.suffix_cost:g} per cycle")
    print(f"  prefix: {marks(p.prefix) or '(starts accepting)'}")
    print(f"  suffix: {marks(p.suffix)}")

# %% The plans on the map, when matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt is not None:
    pos = {r.id: r.pos for r in scenario.regions}
    fig, ax = plt.subplots(figsize=(9, 6))
    for e in scenario.edges:
        (x0, y0), (x1, y1) = pos[e.source], pos[e.target]
        ax.plot([x0, x1], [y0, y1], color="0.85", linewidth=0.5, zorder=1)
    for r in scenario.regions:
        if r.labels:
            ax.annotate(",".join(r.labels), r.pos, fontsize=7, color="0.3")
    for i, p in enumerate(x for x in plans if x.found):
        xs, ys = zip(*(pos[s.region] for s in p.steps + p.suffix[:1]))
        offset = 0.06 * i  # so that plans along one aisle stay apart
        ax.plot([x + offset for x in xs], [y + offset for y in ys], linewidth=1.5,
                label=p.agent, zorder=2)
    ax.set_aspect("equal")
    ax.invert_yaxis()
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(f"{scenario.name}: initial plans")
    fig.savefig("depot-plans.png", dpi=120, bbox_inches="tight")
    print("plot: depot-plans.png")

# %% Run it as agent processes for 600 ticks, then read the run back.
with tempfile.TemporaryDirectory() as out:
    result = couplet.run(scenario_path, out, ticks=600, report=False)
    run = couplet.read_run(out)
    arrivals = sum(1 for e in run.events if e["event"] == "arrive")
    print(f"run ok: {result.ok}, {len(run.events)} trace events, {arrivals} arrivals, "
          f"verdict: {run.verification.verdict}")
