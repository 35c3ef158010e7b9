#!/usr/bin/env python3
"""Checks a couplet scenario (format v1) without the C++ loader, so the config generators can
prove what they emit is well formed. Standard library only.

Usage: scenario_lint.py SCENARIO.json [--quiet]   (exit 0 ok, 2 errors; warnings on stderr)
"""

import json
import math
import os
import re
import sys
from collections import deque
import heapq

ID_RE = re.compile(r"^[A-Za-z0-9_.-]+$")
PROP_RE = re.compile(r"^[a-z_][a-z0-9_]*$")
GROUP_RE = re.compile(r"^[A-Za-z0-9_-]+$")
COLOR_RE = re.compile(r"^#[0-9a-fA-F]{6}$")
FREE_CHARS = set(".GS")
BLOCKED_CHARS = set("@OTW")

TOP_KEYS = {"name", "description", "workspace", "groups", "run", "failures"}
REGION_KEYS = {"id", "pos", "labels", "tags"}
EDGE_KEYS = {"from", "to", "weight", "directed"}
GROUP_KEYS = {"name", "workspace", "task", "speed", "importance", "inherits", "color", "agents"}
AGENT_KEYS = {"id", "start"}
RUN_KEYS = {"horizon", "ultimate_time", "suffix_weight", "help_weight", "tick",
            "self_loop_weight", "couple_weight"}
FAILURE_KEYS = {"agent", "at", "kind", "repair_at"}


class LintError(Exception):
    pass


def _num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


class Model:
    """The resolved scenario: regions, undirected adjacency, group partial workspaces."""

    def __init__(self):
        self.regions = []      # list of dicts: id, pos, labels, tags
        self.index = {}        # id -> position in regions
        self.edges = []        # (from_id, to_id, weight, directed)
        self.adj = {}          # id -> {neighbour id: weight} (undirected view)
        self.groups = []       # dicts from the JSON plus "ws": set of ids
        self.run = {}

    def labels_of(self, rid):
        return self.regions[self.index[rid]]["labels"]

    def regions_with(self, label, within=None):
        ids = within if within is not None else self.index.keys()
        return sorted(r for r in ids if label in self.labels_of(r))

    def induced_edges(self, ws):
        return [(a, b) for a, b, _, _ in self.edges if a in ws and b in ws]

    def components(self, ws):
        seen, comps = set(), []
        for start in sorted(ws, key=lambda r: self.index[r]):
            if start in seen:
                continue
            comp, todo = set([start]), deque([start])
            seen.add(start)
            while todo:
                u = todo.popleft()
                for v in self.adj[u]:
                    if v in ws and v not in seen:
                        seen.add(v)
                        comp.add(v)
                        todo.append(v)
            comps.append(comp)
        return comps

    def reachable(self, src, ws):
        seen, todo = {src}, deque([src])
        while todo:
            u = todo.popleft()
            for v in self.adj[u]:
                if v in ws and v not in seen:
                    seen.add(v)
                    todo.append(v)
        return seen

    def distances(self, src, ws):
        """Shortest path lengths from src inside ws (undirected view)."""
        dist, heap = {src: 0.0}, [(0.0, src)]
        while heap:
            d, u = heapq.heappop(heap)
            if d > dist[u]:
                continue
            for v, w in self.adj[u].items():
                if v in ws and d + w < dist.get(v, math.inf):
                    dist[v] = d + w
                    heapq.heappush(heap, (d + w, v))
        return dist

    def borders(self, ws_a, ws_b):
        """Edges with one end only in ws_a and the other only in ws_b."""
        out = []
        for a, b, _, _ in self.edges:
            for u, v in ((a, b), (b, a)):
                if u in ws_a and u not in ws_b and v in ws_b and v not in ws_a:
                    out.append((u, v))
        return out


# ---------------------------------------------------------------------------------------------
# LTL: just enough to list propositions with their polarity (docs/design.md §3.3).

_TOKEN_RE = re.compile(r"\s*(<->|->|\[\]|<>|&&|\|\||[!&|()]|[A-Za-z_][A-Za-z0-9_]*|[01])")
_UNARY = {"!", "X", "F", "G", "[]", "<>"}
_BINARY_TEMPORAL = {"U", "R", "W", "M"}
_CONSTANTS = {"true", "false", "0", "1"}


def _tokenize(text):
    tokens, pos = [], 0
    while text[pos:].strip():
        m = _TOKEN_RE.match(text, pos)
        if not m:
            col = pos + len(text[pos:]) - len(text[pos:].lstrip()) + 1
            raise LintError(f"column {col}: unexpected character {text[col - 1]!r}")
        tokens.append((m.group(1), m.start(1) + 1))
        pos = m.end()
    tokens.append(("$", len(text) + 1))
    return tokens


def ltl_parse(text):
    """Parses an LTL string into nested tuples: ('ap', name), ('const',), (op, child...).

    Precedence, loosest first: -> <-> (right), || , &&, U R W M (right), unary ! X F G [] <>.
    """
    tokens, i = _tokenize(text), 0

    def peek():
        return tokens[i][0]

    def take(expected=None):
        nonlocal i
        tok, col = tokens[i]
        if expected is not None and tok != expected:
            raise LintError(f"column {col}: expected {expected!r}, found {tok!r}")
        i += 1
        return tok

    def implication():
        left = disj()
        if peek() in ("->", "<->"):
            op = take()
            return (op, left, implication())
        return left

    def disj():
        node = conj()
        while peek() in ("||", "|"):
            take()
            node = ("||", node, conj())
        return node

    def conj():
        node = until()
        while peek() in ("&&", "&"):
            take()
            node = ("&&", node, until())
        return node

    def until():
        left = unary()
        if peek() in _BINARY_TEMPORAL:
            op = take()
            return (op, left, until())
        return left

    def unary():
        tok, col = tokens[i]
        if tok in _UNARY:
            take()
            return (tok, unary())
        if tok == "(":
            take()
            node = implication()
            take(")")
            return node
        if tok in _CONSTANTS:
            take()
            return ("const",)
        if PROP_RE.match(tok):
            take()
            return ("ap", tok)
        raise LintError(f"column {col}: expected a proposition or '(' but found {tok!r}")

    tree = implication()
    if peek() != "$":
        raise LintError(f"column {tokens[i][1]}: unexpected {peek()!r} after the formula")
    return tree


def ltl_propositions(text):
    """Returns {prop: set of polarities (+1 positive, -1 negated)} of an LTL string."""
    props = {}

    def walk(node, pol):
        op = node[0]
        if op == "ap":
            props.setdefault(node[1], set()).update(pol)
        elif op == "!":
            walk(node[1], {-p for p in pol})
        elif op == "->":
            walk(node[1], {-p for p in pol})
            walk(node[2], pol)
        elif op == "<->":
            walk(node[1], {1, -1})
            walk(node[2], {1, -1})
        elif op != "const":
            for child in node[1:]:
                walk(child, pol)

    walk(ltl_parse(text), {1})
    return props


# ---------------------------------------------------------------------------------------------


def _read_map(path):
    try:
        with open(path, encoding="ascii") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise LintError(f"{path}: cannot read map ({e.strerror})")
    header = {}
    i = 0
    while i < len(lines) and lines[i].strip() != "map":
        parts = lines[i].split()
        if len(parts) != 2:
            raise LintError(f"{path}:{i + 1}: expected 'key value' header line")
        header[parts[0]] = parts[1]
        i += 1
    if i == len(lines):
        raise LintError(f"{path}: missing 'map' line")
    for key in ("type", "height", "width"):
        if key not in header:
            raise LintError(f"{path}: header lacks '{key}'")
    h, w = int(header["height"]), int(header["width"])
    rows = lines[i + 1:]
    if len(rows) != h:
        raise LintError(f"{path}: {len(rows)} rows, header says height {h}")
    for r, row in enumerate(rows):
        if len(row) != w:
            raise LintError(f"{path}:{i + 2 + r}: row has {len(row)} cells, width is {w}")
        for c, ch in enumerate(row):
            if ch not in FREE_CHARS and ch not in BLOCKED_CHARS:
                raise LintError(f"{path}:{i + 2 + r}:{c + 1}: unknown map character {ch!r}")
    return h, w, rows


def _load_grid(ws, base_dir, model, where):
    path = os.path.join(base_dir, ws["map"])
    h, w, rows = _read_map(path)
    conn = ws.get("connectivity", 4)
    if conn not in (4, 8):
        raise LintError(f"{where}/connectivity: expected 4 or 8")
    size = ws.get("cell_size", 1.0)
    if not _num(size) or size <= 0:
        raise LintError(f"{where}/cell_size: expected a positive number")
    free = lambda r, c: 0 <= r < h and 0 <= c < w and rows[r][c] in FREE_CHARS
    for r in range(h):
        for c in range(w):
            if free(r, c):
                rid = f"r{r}c{c}"
                model.index[rid] = len(model.regions)
                model.regions.append({"id": rid, "pos": [(c + 0.5) * size, (r + 0.5) * size],
                                      "labels": [], "tags": [], "cell": (r, c)})
    for k, lab in enumerate(ws.get("labels", [])):
        p = f"{where}/labels/{k}"
        cells = []
        ints = lambda v, n: isinstance(v, list) and len(v) == n and all(
            isinstance(k, int) and not isinstance(k, bool) for k in v)
        if "cell" in lab:
            if not ints(lab["cell"], 2):
                raise LintError(f"{p}/cell: expected [row, col]")
            r, c = lab["cell"]
            cells = [(r, c)]
        elif "rect" in lab:
            if not ints(lab["rect"], 4):
                raise LintError(f"{p}/rect: expected [row0, col0, row1, col1]")
            r0, c0, r1, c1 = lab["rect"]
            cells = [(r, c) for r in range(r0, r1 + 1) for c in range(c0, c1 + 1)]
        else:
            raise LintError(f"{p}: expected 'cell' or 'rect'")
        for name in lab.get("labels", []):
            if not PROP_RE.match(name):
                raise LintError(f"{p}/labels: {name!r} is not a proposition name")
        for r, c in cells:
            if not free(r, c):
                raise LintError(f"{p}: cell [{r}, {c}] is blocked or outside the map")
            reg = model.regions[model.index[f"r{r}c{c}"]]
            for name in lab.get("labels", []):
                if name not in reg["labels"]:
                    reg["labels"].append(name)
    steps = [(0, 1), (1, 0)]
    if conn == 8:
        steps += [(1, 1), (1, -1)]
    for r in range(h):
        for c in range(w):
            if not free(r, c):
                continue
            for dr, dc in steps:
                r2, c2 = r + dr, c + dc
                if not free(r2, c2):
                    continue
                if dr and dc and not (free(r, c2) and free(r2, c)):
                    continue  # never cut a blocked corner
                model.edges.append((f"r{r}c{c}", f"r{r2}c{c2}",
                                    math.hypot(dr, dc) * size, False))


def _load_explicit(ws, model, where):
    for k, reg in enumerate(ws.get("regions", [])):
        p = f"{where}/regions/{k}"
        extra = set(reg) - REGION_KEYS
        if extra:
            raise LintError(f"{p}: unknown key {sorted(extra)[0]!r}")
        rid = reg.get("id")
        if not isinstance(rid, str) or not ID_RE.match(rid):
            raise LintError(f"{p}/id: expected a string matching [A-Za-z0-9_.-]+")
        if rid in model.index:
            raise LintError(f"{p}/id: duplicate region id {rid!r}")
        pos = reg.get("pos")
        if not (isinstance(pos, list) and len(pos) == 2 and all(_num(v) for v in pos)):
            raise LintError(f"{p}/pos: expected [x, y] of finite numbers")
        labels = reg.get("labels", [])
        for j, name in enumerate(labels):
            if not isinstance(name, str) or not PROP_RE.match(name):
                raise LintError(f"{p}/labels/{j}: {name!r} is not a proposition name")
        tags = reg.get("tags", [])
        if not all(isinstance(t, str) for t in tags):
            raise LintError(f"{p}/tags: expected strings")
        model.index[rid] = len(model.regions)
        model.regions.append({"id": rid, "pos": pos, "labels": list(labels), "tags": list(tags)})
    seen = set()
    for k, e in enumerate(ws.get("edges", [])):
        p = f"{where}/edges/{k}"
        if isinstance(e, list):
            if len(e) != 2:
                raise LintError(f"{p}: expected [from, to]")
            a, b, weight, directed = e[0], e[1], None, False
        elif isinstance(e, dict):
            extra = set(e) - EDGE_KEYS
            if extra:
                raise LintError(f"{p}: unknown key {sorted(extra)[0]!r}")
            a, b, weight, directed = e.get("from"), e.get("to"), e.get("weight"), e.get(
                "directed", False)
        else:
            raise LintError(f"{p}: expected [from, to] or an object")
        for end, name in ((a, "from"), (b, "to")):
            if end not in model.index:
                raise LintError(f"{p}: unknown region {end!r} ({name})")
        if a == b:
            raise LintError(f"{p}: self-loop on {a!r}")
        if weight is None:
            pa, pb = model.regions[model.index[a]]["pos"], model.regions[model.index[b]]["pos"]
            weight = math.hypot(pa[0] - pb[0], pa[1] - pb[1])
            if weight <= 0:
                raise LintError(f"{p}: regions {a!r} and {b!r} share a position")
        elif not _num(weight) or weight <= 0:
            raise LintError(f"{p}/weight: expected a positive number")
        key = (a, b) if directed else tuple(sorted((a, b)))
        if (key, directed) in seen:
            raise LintError(f"{p}: duplicate edge {a!r}-{b!r}")
        seen.add((key, directed))
        model.edges.append((a, b, float(weight), bool(directed)))


def _select(model, selectors, where):
    if not isinstance(selectors, list) or not selectors:
        raise LintError(f"{where}: expected a non-empty list of selectors")
    out = set()
    for k, s in enumerate(selectors):
        p = f"{where}/{k}"
        if isinstance(s, str):
            if s not in model.index:
                raise LintError(f"{p}: unknown region {s!r}")
            out.add(s)
        elif isinstance(s, dict) and "rect" in s:
            rect = s["rect"]
            if not (isinstance(rect, list) and len(rect) == 4 and all(_num(v) for v in rect)):
                raise LintError(f"{p}/rect: expected [x0, y0, x1, y1] in metres")
            x0, y0, x1, y1 = rect
            out.update(r["id"] for r in model.regions
                       if x0 <= r["pos"][0] <= x1 and y0 <= r["pos"][1] <= y1)
        elif isinstance(s, dict) and "tag" in s:
            hit = {r["id"] for r in model.regions if s["tag"] in r["tags"]}
            if not hit:
                raise LintError(f"{p}/tag: no region has tag {s['tag']!r}")
            out.update(hit)
        elif isinstance(s, dict) and s.get("all") is True:
            out.update(model.index)
        else:
            raise LintError(f"{p}: expected a region id, {{rect}}, {{tag}} or {{all: true}}")
    if not out:
        raise LintError(f"{where}: selects no region")
    return out


def lint(scn, base_dir, warn=None):
    """Validates a parsed scenario; returns a Model. Raises LintError naming the JSON path."""
    warn = warn or (lambda msg: print(f"warning: {msg}", file=sys.stderr))
    if not isinstance(scn, dict):
        raise LintError("/: expected an object")
    extra = set(scn) - TOP_KEYS
    if extra:
        raise LintError(f"/{sorted(extra)[0]}: unknown key")
    if not isinstance(scn.get("name"), str):
        raise LintError("/name: expected a string")
    model = Model()
    ws = scn.get("workspace")
    if not isinstance(ws, dict):
        raise LintError("/workspace: expected an object")
    if "map" in ws:
        _load_grid(ws, base_dir, model, "/workspace")
    else:
        _load_explicit(ws, model, "/workspace")
    if not model.regions:
        raise LintError("/workspace: no regions")
    model.adj = {r["id"]: {} for r in model.regions}
    for a, b, w, _ in model.edges:
        model.adj[a][b] = min(w, model.adj[a].get(b, math.inf))
        model.adj[b][a] = min(w, model.adj[b].get(a, math.inf))

    groups = scn.get("groups")
    if not isinstance(groups, list) or not groups:
        raise LintError("/groups: expected at least one group")
    names, agent_ids = set(), set()
    for k, g in enumerate(groups):
        p = f"/groups/{k}"
        extra = set(g) - GROUP_KEYS
        if extra:
            raise LintError(f"{p}/{sorted(extra)[0]}: unknown key")
        name = g.get("name")
        if not isinstance(name, str) or not GROUP_RE.match(name):
            raise LintError(f"{p}/name: expected a string matching [A-Za-z0-9_-]+")
        if name in names:
            raise LintError(f"{p}/name: duplicate group {name!r}")
        names.add(name)
        if not isinstance(g.get("task"), str):
            raise LintError(f"{p}/task: expected an LTL string")
        if not _num(g.get("speed")) or g["speed"] <= 0:
            raise LintError(f"{p}/speed: expected a positive number")
        if not isinstance(g.get("importance", 0), int):
            raise LintError(f"{p}/importance: expected an integer")
        if "color" in g and not COLOR_RE.match(g["color"]):
            raise LintError(f"{p}/color: expected #rrggbb")
        wsel = _select(model, g.get("workspace"), f"{p}/workspace")
        agents = g.get("agents")
        if not isinstance(agents, list) or not agents:
            raise LintError(f"{p}/agents: expected at least one agent")
        for j, a in enumerate(agents):
            ap = f"{p}/agents/{j}"
            extra = set(a) - AGENT_KEYS
            if extra:
                raise LintError(f"{ap}/{sorted(extra)[0]}: unknown key")
            if not isinstance(a.get("id"), str) or not ID_RE.match(a["id"]):
                raise LintError(f"{ap}/id: expected a string matching [A-Za-z0-9_.-]+")
            if a["id"] in agent_ids:
                raise LintError(f"{ap}/id: duplicate agent id {a['id']!r}")
            agent_ids.add(a["id"])
            if a.get("start") not in model.index:
                raise LintError(f"{ap}/start: unknown region {a.get('start')!r}")
            if a["start"] not in wsel:
                raise LintError(f"{ap}/start: region {a['start']!r} is outside the group's "
                                "partial workspace")
        model.groups.append(dict(g, ws=wsel))
        comps = model.components(wsel)
        if len(comps) > 1:
            first = model.reachable(agents[0]["start"], wsel)
            cut = sorted(wsel - first, key=lambda r: model.index[r])
            warn(f"{p}/workspace: not connected; unreachable from {agents[0]['start']}: "
                 + ", ".join(cut))
    for k, g in enumerate(groups):
        for j, other in enumerate(g.get("inherits", [])):
            if other not in names:
                raise LintError(f"/groups/{k}/inherits/{j}: unknown group {other!r}")

    # Propositions: each must label a region; remote ones only positively (Semantics 3).
    for k, g in enumerate(model.groups):
        try:
            props = ltl_propositions(g["task"])
        except LintError as e:
            raise LintError(f"/groups/{k}/task: {e}")
        g["props"] = props
        g["local"], g["remote"] = set(), set()
        for prop, pols in sorted(props.items()):
            if not model.regions_with(prop):
                raise LintError(f"/groups/{k}/task: proposition {prop!r} labels no region")
            if model.regions_with(prop, g["ws"]):
                g["local"].add(prop)
            else:
                g["remote"].add(prop)
                if -1 in pols:
                    raise LintError(f"/groups/{k}/task: remote proposition {prop!r} occurs "
                                    "negated")

    run = scn.get("run", {})
    extra = set(run) - RUN_KEYS
    if extra:
        raise LintError(f"/run/{sorted(extra)[0]}: unknown key")
    for key in ("horizon", "ultimate_time", "tick"):
        if key in run and (not _num(run[key]) or run[key] <= 0):
            raise LintError(f"/run/{key}: expected a positive number")
    for key in ("suffix_weight", "help_weight", "self_loop_weight"):
        if key in run and (not _num(run[key]) or run[key] < 0):
            raise LintError(f"/run/{key}: expected a number >= 0")
    model.run = run

    for k, f in enumerate(scn.get("failures", [])):
        p = f"/failures/{k}"
        extra = set(f) - FAILURE_KEYS
        if extra:
            raise LintError(f"{p}/{sorted(extra)[0]}: unknown key")
        if f.get("agent") not in agent_ids:
            raise LintError(f"{p}/agent: unknown agent {f.get('agent')!r}")
        if f.get("kind") not in ("break", "crash"):
            raise LintError(f"{p}/kind: expected 'break' or 'crash'")
        if not _num(f.get("at")) or f["at"] < 0:
            raise LintError(f"{p}/at: expected a time >= 0")
        if "repair_at" in f and (not _num(f["repair_at"]) or f["repair_at"] <= f["at"]):
            raise LintError(f"{p}/repair_at: expected a time after 'at'")
    return model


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


def lint_file(path, warn=None):
    try:
        with open(path, encoding="utf-8") as f:
            scn = json.load(f)
    except json.JSONDecodeError as e:
        raise LintError(f"{path}:{e.lineno}:{e.colno}: {e.msg}")
    try:
        return lint(scn, os.path.dirname(os.path.abspath(path)), warn)
    except LintError as e:
        raise LintError(f"{path}: {e}")


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        model = lint_file(argv[1])
    except LintError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if "--quiet" not in argv:
        print(f"{argv[1]}: {len(model.regions)} regions, {len(model.edges)} edges")
        for g in model.groups:
            print(f"  {g['name']}: {len(g['ws'])} regions, {len(model.induced_edges(g['ws']))} "
                  f"edges, {len(g['agents'])} agents, local {sorted(g['local'])}, "
                  f"remote {sorted(g['remote'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
