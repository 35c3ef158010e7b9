"""couplet.build / couplet.plan: the products and initial plans `couplet build` / `plan` give."""

import pytest

import couplet


def test_depot_plans_equal_the_cli_json(cli):
    plans = couplet.plan("configs/depot-small.json")
    expected = cli.json("plan", "configs/depot-small.json", "--json")
    assert [p.agent for p in plans] == [e["agent"] for e in expected] == ["c1", "k1"]
    for p, e in zip(plans, expected):
        assert p.found and e["found"]
        assert p.prefix_cost == e["prefix"]["cost"]
        assert p.suffix_cost == e["suffix"]["cost"]
        assert p.total_cost == e["total_cost"]
        assert p.gamma == e["gamma"] == len(p.prefix)
        assert len(p.suffix) == e["suffix"]["length"]
        assert p.regions == [s["region"] for s in e["plan"]]
        assert [s.state for s in p.steps] == [s["state"] for s in e["plan"]]


def test_a_plan_walks_edges_of_the_workspace_and_reaches_the_tasks_labels():
    s = couplet.load_scenario("configs/depot-small.json")
    adjacent = {(e.source, e.target) for e in s.edges} | \
        {(e.target, e.source) for e in s.edges if not e.directed}
    for p in couplet.plan("configs/depot-small.json"):
        group = next(g for g in s.groups if g.name == p.group)
        start = next(a.start for a in group.agents if a.id == p.agent)
        assert p.regions[0] == start
        lasso = p.regions + [p.suffix[0].region]
        for a, b in zip(lasso, lasso[1:]):
            assert a == b or (a, b) in adjacent, (p.agent, a, b)
        visited = {label for rid in (st.region for st in p.suffix)
                   for label in s.region(rid).labels}
        assert set(group.local) <= visited


def test_warehouse_plans_mark_their_requests_as_the_cli_does(cli):
    plans = couplet.plan("configs/warehouse.json")
    expected = cli.json("plan", "configs/warehouse.json", "--json")
    marked = [(p.agent, i, s.req) for p in plans for i, s in enumerate(p.steps) if s.req]
    assert marked == [(e["agent"], i, tuple(st["req"])) for e in expected
                      for i, st in enumerate(e["plan"]) if "req" in st]
    assert marked, "the warehouse has couple-edges on some initial plan"
    assert [p.couple_edges for p in plans] == [e["couple_edges"] for e in expected]


def test_one_agent_only():
    (p,) = couplet.plan("configs/depot-small.json", agent="k1")
    assert p.agent == "k1" and p.group == "checkers"


def test_build_sizes_equal_the_cli(cli, tmp_path):
    models = couplet.build("configs/depot-small.json", tmp_path / "py")
    expected = cli.json("build", "configs/depot-small.json", "-o", str(tmp_path / "cli"), "--json")
    assert [(m.group, m.nba, m.product, m.image_bytes) for m in models] == \
        [(e["group"], e["nba"], e["product"], e["image_bytes"]) for e in expected]
    assert (tmp_path / "py" / "collectors.img").stat().st_size == models[0].image_bytes


def test_unknown_agent_raises_the_cli_message(cli):
    with pytest.raises(couplet.Error) as caught:
        couplet.plan("configs/depot-small.json", agent="nobody")
    assert cli.run("plan", "configs/depot-small.json", "--agent", "nobody").stderr == \
        f"couplet plan: {caught.value}\n"
