"""What `couplet check --json --graph` says about a scenario, for the config generators: the
loader, the task parser and the distances are the host CLI's, so a generator proves its output
with the same code that will run it. Also the JSON layout the generated configs are written in.
Standard library only.

The CLI is $COUPLET, or build/bin/couplet in the source tree.
"""

import json
import os
import subprocess
import tempfile
from collections import deque

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class CheckError(Exception):
    pass


def couplet_cli():
    path = os.environ.get("COUPLET") or os.path.join(ROOT, "build", "bin", "couplet")
    if not os.access(path, os.X_OK):
        raise CheckError(f"no couplet CLI at {path}: build it (scripts/setup.sh) or set COUPLET")
    return path


class Group:
    """One entry of the check's "groups", with its region lists as sets."""

    def __init__(self, j):
        self.name = j["name"]
        self.members = set(j["members"])
        self.edges = j["edges"]  # edges with both ends in the partial workspace
        self.agents = j["agents"]
        self.speed = j["speed"]
        self.importance = j["importance"]
        self.inherits = j["inherits"]
        self.props = j["propositions"]
        self.local, self.remote = set(j["local"]), set(j["remote"])
        self.unreachable = j["unreachable"]
        self.avoids = set(j["avoids"])
        # {from: {to: metres}} inside members minus the regions labelled by `avoids`, from every
        # labelled region and every start there.
        self.distances = j["distances"]


class Facts:
    """The checked scenario: regions with their labels, adjacency, groups, bordering, run."""

    def __init__(self, j):
        self.json = j
        graph = j["graph"]
        self.regions = [r["id"] for r in graph["regions"]]
        self.labels = {r["id"]: r["labels"] for r in graph["regions"]}
        self.edge_count = j["edges"]
        self.adj = {r: set() for r in self.regions}
        for e in graph["edges"]:
            self.adj[e["from"]].add(e["to"])
            if not e["directed"]:
                self.adj[e["to"]].add(e["from"])
        self.groups = [Group(g) for g in j["groups"]]
        self.bordering = {(b["a"], b["b"]): b for b in j["bordering"]}
        self.run = j["run"]
        self.warnings = j["warnings"]

    def regions_with(self, label, within=None):
        ids = self.regions if within is None else within
        return sorted(r for r in ids if label in self.labels[r])

    def reachable(self, src, within):
        """Regions of `within` reachable from src along edges inside it."""
        seen, todo = {src}, deque([src])
        while todo:
            for v in self.adj[todo.popleft()]:
                if v in within and v not in seen:
                    seen.add(v)
                    todo.append(v)
        return seen


def check(scn, files=None):
    """Writes scn (and files: {relative path: text}, e.g. its map) to a temporary directory, runs
    `couplet check --json --graph` on it and returns its Facts. CheckError with the CLI's message
    when the scenario is refused."""
    cli = couplet_cli()
    with tempfile.TemporaryDirectory() as tmp:
        for rel, text in (files or {}).items():
            os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
            with open(os.path.join(tmp, rel), "w", encoding="utf-8") as f:
                f.write(text)
        path = os.path.join(tmp, "scenario.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(scn, f)
        r = subprocess.run([cli, "check", path, "--json", "--graph"], capture_output=True,
                           text=True, check=False)
    if r.returncode != 0:
        msg = r.stderr.strip().replace(path + ": ", "").replace(tmp + os.sep, "")
        raise CheckError(msg or f"couplet check exited with {r.returncode}")
    return Facts(json.loads(r.stdout))


def dumps(value, width=100, indent=0, lead=0):
    """JSON text: containers that fit on one line stay on it, others open one item a line.

    lead is how many characters precede the value on its first line (indent and key)."""
    flat = json.dumps(value, ensure_ascii=False)
    if lead + len(flat) <= width or not isinstance(value, (list, dict)) or not value:
        return flat
    pad = " " * (indent + 2)
    if isinstance(value, dict):
        items = []
        for k, v in value.items():
            key = f"{pad}{json.dumps(k)}: "
            items.append(key + dumps(v, width, indent + 2, len(key)))
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}"
    items = [pad + dumps(v, width, indent + 2, len(pad)) for v in value]
    return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]"


def zone_groups(groups, zones):
    """Scenario groups from (name, task, speed, importance, inherits, color, agents) rows, each
    group's workspace the map rectangle zones[name] and each agent (id, (row, col)) starting on
    its cell."""
    return [{
        "name": name,
        "workspace": [{"rect": zones[name]}],
        "task": task,
        "speed": speed,
        "importance": importance,
        "inherits": inherits,
        "color": color,
        "agents": [{"id": a, "start": f"r{r}c{c}"} for a, (r, c) in agents],
    } for name, task, speed, importance, inherits, color, agents in groups]


def generator_main(argv, doc, scenario, check, map_text, stats):
    """A map generator's command line: `map` prints the map, `config` the scenario (in the
    layout of dumps()), `--stats` adds check(scenario)'s figures through stats() on stderr.
    check() proves the scenario first, whichever is printed."""
    import sys
    if not argv or argv[0] not in ("map", "config"):
        print(doc.strip(), file=sys.stderr)
        return 2
    scn = scenario()
    checked = check(scn)
    if argv[0] == "map":
        sys.stdout.write(map_text())
    else:
        text = dumps(scn) + "\n"
        assert json.loads(text) == scn
        sys.stdout.write(text)
    if "--stats" in argv:
        stats(checked)
    return 0
