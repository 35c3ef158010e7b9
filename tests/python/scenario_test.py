"""couplet.load_scenario / check: what `couplet check --json --graph` reports, and its errors."""

import json

import pytest

import couplet


def test_depot_regions_edges_and_groups_match_check(cli):
    s = couplet.load_scenario("configs/depot-small.json")
    j = cli.json("check", "configs/depot-small.json", "--json", "--graph")
    assert s.name == "depot-small"
    assert len(s.regions) == j["regions"] == 122
    assert len(s.edges) == j["edges"]
    assert [g.name for g in s.groups] == [g["name"] for g in j["groups"]]
    assert [a.id for a in s.agents] == [a["id"] for g in j["groups"] for a in g["agents"]]
    assert [(e.source, e.target, e.weight) for e in s.edges] == \
        [(e["from"], e["to"], e["weight"]) for e in j["graph"]["edges"]]


def test_depot_labels_name_regions_and_groups_hold_their_task(cli):
    s = couplet.load_scenario("configs/depot-small.json")
    collectors = next(g for g in s.groups if g.name == "collectors")
    assert collectors.task == "[]<> g && [](g -> <> r)"
    assert collectors.local == ["g", "r"]
    for label in collectors.propositions:
        assert s.labels[label], label
        for rid in s.labels[label]:
            assert label in s.region(rid).labels
    assert collectors.agents[0].start in collectors.regions
    assert couplet.check("configs/depot-small.json").groups == s.groups


def test_bad_scenario_raises_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"name": "x"}))
    with pytest.raises(couplet.Error) as caught:
        couplet.load_scenario(bad)
    done = cli.run("check", str(bad))
    assert done.returncode == 2
    assert done.stderr == f"couplet check: {caught.value}\n"
    assert "missing required key 'workspace'" in str(caught.value)
    assert isinstance(caught.value, ValueError)


def test_missing_file_raises_the_cli_message(cli, tmp_path):
    missing = tmp_path / "nowhere.json"
    with pytest.raises(couplet.Error) as caught:
        couplet.check(missing)
    assert cli.run("check", str(missing)).stderr == f"couplet check: {caught.value}\n"
