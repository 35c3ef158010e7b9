"""couplet from Python: scenarios, automata, plans and runs as plain objects.

Every function runs the same code as the ``couplet`` command of the same name, in this process,
and raises :class:`Error` (a ``ValueError``) with the message the command prints for that input
(without its ``couplet NAME:`` prefix). Runs start ``couplet-agent`` processes, as
``couplet run`` does; see docs/python.md.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

from . import _couplet

__all__ = [
    "Error", "Infeasible", "version",
    "Region", "Edge", "Agent", "Group", "Scenario", "load_scenario", "check",
    "Cube", "Transition", "State", "Automaton", "translate",
    "GroupModel", "build",
    "Step", "Plan", "plan",
    "Verification", "RunResult", "Run", "run", "read_run", "verify", "find_agent",
]

Error = _couplet.Error  # bad input or usage: the CLI's exit code 2
Infeasible = _couplet.Infeasible  # well-formed but unsatisfiable: the CLI's exit code 1
version: str = _couplet.version


def _command(name: str, args: Sequence[str]) -> tuple[int, Any]:
    """Runs `couplet NAME ARGS` in-process; its exit code and its stdout parsed as JSON."""
    code, out, _ = _couplet.run_command(name, [str(a) for a in args])
    return code, json.loads(out)


def _text(name: str, args: Sequence[str]) -> str:
    _, out, _ = _couplet.run_command(name, [str(a) for a in args])
    return out.decode()


# --- scenarios --------------------------------------------------------------------------------

@dataclass(frozen=True)
class Region:
    id: str
    pos: tuple[float, float]
    labels: list[str]
    tags: list[str]


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    weight: float
    directed: bool


@dataclass(frozen=True)
class Agent:
    id: str
    start: str  # region id


@dataclass
class Group:
    name: str
    task: str
    agents: list[Agent]
    speed: float
    importance: int
    inherits: list[str]
    propositions: list[str]
    local: list[str]
    remote: list[str]
    regions: list[str] = field(repr=False)  # the partial workspace's region ids
    edge_count: int = field(repr=False)
    avoids: list[str] = field(repr=False)  # propositions the task forbids for good
    unreachable: list[str] = field(repr=False)
    distances: dict[str, dict[str, float]] = field(repr=False)
    color: str = field(repr=False)


@dataclass
class Scenario:
    """A scenario as `couplet check --json --graph` reports it."""

    name: str
    path: str
    description: str = field(repr=False)
    workspace: dict[str, Any] = field(repr=False)
    groups: list[Group]
    regions: list[Region] = field(repr=False)
    edges: list[Edge] = field(repr=False)
    bordering: list[dict[str, Any]] = field(repr=False)
    run: dict[str, Any] = field(repr=False)
    failures: int = field(repr=False)
    warnings: list[str] = field(repr=False)

    @property
    def agents(self) -> list[Agent]:
        return [a for g in self.groups for a in g.agents]

    @property
    def labels(self) -> dict[str, list[str]]:
        """Each label and the ids of the regions holding it."""
        out: dict[str, list[str]] = {}
        for r in self.regions:
            for label in r.labels:
                out.setdefault(label, []).append(r.id)
        return out

    def region(self, region_id: str) -> Region:
        for r in self.regions:
            if r.id == region_id:
                return r
        raise KeyError(region_id)


def _group(g: dict[str, Any]) -> Group:
    return Group(name=g["name"], task=g["task"], agents=[Agent(**a) for a in g["agents"]],
                 speed=g["speed"], importance=g["importance"], inherits=g["inherits"],
                 propositions=g["propositions"], local=g["local"], remote=g["remote"],
                 regions=g["members"], edge_count=g["edges"], avoids=g["avoids"],
                 unreachable=g["unreachable"], distances=g["distances"], color=g["color"])


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Loads and checks a scenario (what `couplet check` validates); raises Error if it is bad."""
    _, j = _command("check", [os.fspath(path), "--json", "--graph"])
    graph = j["graph"]
    return Scenario(
        name=j["name"], path=j["path"], description=j["description"], workspace=j["workspace"],
        groups=[_group(g) for g in j["groups"]],
        regions=[Region(r["id"], tuple(r["pos"]), r["labels"], r["tags"])
                 for r in graph["regions"]],
        edges=[Edge(e["from"], e["to"], e["weight"], e["directed"]) for e in graph["edges"]],
        bordering=j["bordering"], run=j["run"], failures=j["failures"], warnings=j["warnings"])


check = load_scenario  # the command's name


# --- automata ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class Cube:
    pos: list[str]
    neg: list[str]


@dataclass(frozen=True)
class Transition:
    target: int
    guard: str  # as text, e.g. "a & !b"
    cubes: list[Cube] = field(repr=False)  # the guard as a disjunction of cubes


@dataclass
class State:
    id: int
    accepting: bool
    edges: list[Transition]


@dataclass
class Automaton:
    """A state-based Büchi automaton, as `couplet translate` builds it."""

    formula: str
    initial: int
    propositions: list[str]
    states: list[State] = field(repr=False)
    _options: tuple[str, ...] = field(default=(), repr=False)

    @property
    def state_count(self) -> int:
        return len(self.states)

    @property
    def edge_count(self) -> int:
        return sum(len(s.edges) for s in self.states)

    @property
    def accepting(self) -> list[int]:
        return [s.id for s in self.states if s.accepting]

    def __repr__(self) -> str:
        return (f"Automaton({self.formula!r}, states={self.state_count}, "
                f"edges={self.edge_count}, accepting={self.accepting}, "
                f"propositions={self.propositions})")

    def to_hoa(self) -> str:
        return _text("translate", [self.formula, "--hoa", *self._options])

    def to_dot(self) -> str:
        return _text("translate", [self.formula, "--dot", *self._options])


def translate(formula: str, simplify: bool = True, reduce: bool = True) -> Automaton:
    """LTL (Spin, Spot or ltl2ba syntax) to a Büchi automaton; Error names the formula column."""
    options = tuple(o for o, on in (("--no-simplify", not simplify), ("--no-reduce", not reduce))
                    if on)
    _, j = _command("translate", [formula, "--json", *options])
    states = [State(s["id"], s["accepting"],
                    [Transition(e["target"], e["guard"], [Cube(c["pos"], c["neg"])
                                                          for c in e["cubes"]])
                     for e in s["edges"]]) for s in j["states"]]
    return Automaton(j["formula"], j["initial"], j["props"], states, options)


# --- products and plans -----------------------------------------------------------------------

@dataclass
class GroupModel:
    """One group's product model, as `couplet build` writes and sizes it."""

    group: str
    image: str
    nba: dict[str, int]
    product: dict[str, int]
    image_bytes: int
    fits: bool
    capacity: dict[str, int] = field(repr=False)
    translate_ms: float = field(repr=False)
    product_ms: float = field(repr=False)


def build(scenario: str | os.PathLike[str], out_dir: str | os.PathLike[str]) -> list[GroupModel]:
    """Builds every group's product (couple-edges included) into OUT_DIR/<group>.img."""
    _, j = _command("build", [os.fspath(scenario), "-o", os.fspath(out_dir), "--json"])
    return [GroupModel(**g) for g in j]


@dataclass(frozen=True)
class Step:
    state: int  # product state
    region: str  # region id
    q: int  # Büchi state
    req: tuple[str, ...] = ()  # propositions requested here (the source of a couple-edge)


@dataclass
class Plan:
    """An agent's initial lasso: steps[:gamma] the prefix, steps[gamma:] the repeated suffix."""

    agent: str
    group: str
    found: bool
    why: str = ""
    steps: list[Step] = field(default_factory=list, repr=False)
    gamma: int = 0
    prefix_cost: float = 0.0
    suffix_cost: float = 0.0
    total_cost: float = 0.0  # prefix_cost + suffix_weight * suffix_cost
    couple_edges: int = 0
    plan_ms: float = field(default=0.0, repr=False)

    @property
    def prefix(self) -> list[Step]:
        return self.steps[:self.gamma]

    @property
    def suffix(self) -> list[Step]:
        return self.steps[self.gamma:]

    @property
    def regions(self) -> list[str]:
        return [s.region for s in self.steps]


def _plan(p: dict[str, Any]) -> Plan:
    if not p["found"]:
        return Plan(p["agent"], p["group"], False, why=p["why"])
    steps = [Step(s["state"], s["region"], s["q"], tuple(s.get("req", ()))) for s in p["plan"]]
    return Plan(p["agent"], p["group"], True, steps=steps, gamma=p["gamma"],
                prefix_cost=p["prefix"]["cost"], suffix_cost=p["suffix"]["cost"],
                total_cost=p["total_cost"], couple_edges=p["couple_edges"], plan_ms=p["plan_ms"])


def plan(scenario: str | os.PathLike[str], agent: Optional[str] = None) -> list[Plan]:
    """Every agent's initial plan (or one agent's), as `couplet plan` computes it. An agent
    without a plan has found=False and why set."""
    args = [os.fspath(scenario), "--json"] + (["--agent", agent] if agent else [])
    _, j = _command("plan", args)
    return [_plan(p) for p in j]


# --- runs -------------------------------------------------------------------------------------

@dataclass
class Verification:
    """A run checked against the true products, as `couplet verify` reports it."""

    ok: bool
    verdict: str
    why: str
    violations: list[dict[str, Any]]
    report: dict[str, Any] = field(repr=False)  # every key of verify.json

    @staticmethod
    def of(j: dict[str, Any]) -> "Verification":
        return Verification(j["ok"], j["verdict"], j["why"], j["violations"], j)


@dataclass
class RunResult:
    ok: bool  # every agent ran and stopped cleanly, and the run verified
    run_dir: str
    summary: dict[str, Any] = field(repr=False)  # summary.json
    verification: Verification


@dataclass
class Run:
    """A run directory read back."""

    run_dir: str
    events: list[dict[str, Any]] = field(repr=False)  # trace.jsonl, one dict per line
    summary: dict[str, Any] = field(repr=False)
    verification: Optional[Verification]  # verify.json, when the run wrote one

    def __repr__(self) -> str:
        return (f"Run({self.run_dir!r}, events={len(self.events)}, "
                f"ticks={self.summary.get('ticks')}, verification={self.verification!r})")


def find_agent() -> str:
    """The couplet-agent binary runs start: $COUPLET_AGENT, else one in the bin/ of the prefix
    this package is installed under, else the build tree's, else one on PATH."""
    env = os.environ.get("COUPLET_AGENT")
    if env:
        return env
    here = Path(__file__).resolve().parent
    for prefix in here.parents:
        candidate = prefix / "bin" / "couplet-agent"
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    try:
        from . import _build_tree
        if os.access(_build_tree.AGENT, os.X_OK):
            return _build_tree.AGENT
    except ImportError:
        pass
    found = shutil.which("couplet-agent")
    if found:
        return found
    raise Error("cannot find couplet-agent; build it or set COUPLET_AGENT to its path")


def _flags(name: str, values: Iterable[str]) -> list[str]:
    out: list[str] = []
    for v in values:
        out += [name, v]
    return out


def run(scenario: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
        ticks: Optional[int] = None, duration: Optional[float] = None, clock: str = "lockstep",
        seed: int = 0, scale: float = 1.0, fail: Iterable[str] = (), repair: Iterable[str] = (),
        chaos: Optional[int] = None, chaos_events: Optional[int] = None,
        trace_bound: Optional[int] = None, report: bool = True,
        agent: Optional[str] = None) -> RunResult:
    """Runs the scenario as `couplet run` does: every agent its own couplet-agent process on
    loopback, the trace recorded into OUT_DIR and verified. fail/repair take the CLI's
    "ID@T[:break|crash]" / "ID@T" strings."""
    args = [os.fspath(scenario), "-o", os.fspath(out_dir), "--json", "--clock", clock,
            "--seed", str(seed), "--scale", repr(scale)]
    for flag, value in (("--ticks", ticks), ("--duration", duration), ("--chaos", chaos),
                        ("--chaos-events", chaos_events), ("--trace-bound", trace_bound)):
        if value is not None:
            args += [flag, str(value)]
    args += _flags("--fail", fail) + _flags("--repair", repair)
    if not report:
        args.append("--no-report")
    binary = agent or find_agent()
    before = os.environ.get("COUPLET_AGENT")
    os.environ["COUPLET_AGENT"] = binary  # where deploy takes the agent binary from
    try:
        code, j = _command("run", args)
    finally:
        if before is None:
            del os.environ["COUPLET_AGENT"]
        else:
            os.environ["COUPLET_AGENT"] = before
    return RunResult(code == 0, os.fspath(out_dir), j["run"], Verification.of(j["verify"]))


def verify(run_dir: str | os.PathLike[str], scenario: Optional[str] = None,
           bound: Optional[float] = None) -> Verification:
    """Verifies a run directory's trace again, as `couplet verify` does."""
    args = [os.fspath(run_dir), "--json"]
    if scenario is not None:
        args += ["--scenario", os.fspath(scenario)]
    if bound is not None:
        args += ["--bound", repr(bound)]
    _, j = _command("verify", args)
    return Verification.of(j)


def read_run(run_dir: str | os.PathLike[str]) -> Run:
    """A run directory's trace (checked line by line), summary and verification."""
    d = Path(run_dir)
    summary_path, verify_path = d / "summary.json", d / "verify.json"
    if not summary_path.is_file():
        raise Error(f"{d}: not a run directory (no summary.json)")
    events = _couplet.read_trace(str(d / "trace.jsonl"))
    summary = json.loads(summary_path.read_text())
    verification = (Verification.of(json.loads(verify_path.read_text()))
                    if verify_path.is_file() else None)
    return Run(str(d), events, summary, verification)
