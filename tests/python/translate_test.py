"""couplet.translate: the automaton `couplet translate` builds, its HOA and DOT, its errors."""

import pytest

import couplet


def stats(cli, formula):
    line = cli.run("translate", formula, "--stats").stdout.split()
    return {k: int(v) for k, v in (f.split("=") for f in line if not f.startswith("time_ms"))}


@pytest.mark.parametrize("formula", ["GF a && GF b", "[]<> g && [](g -> <> r)", "a U (b && X c)"])
def test_sizes_match_the_cli(cli, formula):
    a = couplet.translate(formula)
    expected = stats(cli, formula)
    assert a.state_count == expected["states"]
    assert a.edge_count == expected["edges"]
    assert len(a.accepting) == expected["accepting"]
    assert len(a.propositions) == expected["props"]


def test_gf_a_gf_b_has_three_states_one_accepting():
    a = couplet.translate("GF a && GF b")
    assert a.state_count == 3
    assert a.accepting == [0]
    assert a.propositions == ["a", "b"]
    guards = {(s.id, t.target): t.guard for s in a.states for t in s.edges}
    assert guards[(0, 0)] == "a & b"
    cubes = a.states[0].edges[0].cubes
    assert [(c.pos, c.neg) for c in cubes] == [(["a", "b"], [])]
    assert "states=3" in repr(a)


def test_hoa_and_dot_are_the_cli_output(cli):
    a = couplet.translate("GF a && GF b")
    assert a.to_hoa() == cli.run("translate", "GF a && GF b", "--hoa").stdout
    assert a.to_dot() == cli.run("translate", "GF a && GF b", "--dot").stdout
    assert a.to_hoa().startswith("HOA: v1")


def test_options_reach_the_translator(cli):
    plain = couplet.translate("G (a -> X a) && G a", simplify=False, reduce=False)
    expected = stats(cli, "G (a -> X a) && G a")
    unreduced = cli.run("translate", "G (a -> X a) && G a", "--stats", "--no-simplify",
                        "--no-reduce").stdout
    assert f"states={plain.state_count} " in unreduced
    assert plain.to_hoa() == cli.run("translate", "G (a -> X a) && G a", "--no-simplify",
                                     "--no-reduce").stdout
    assert couplet.translate("G (a -> X a) && G a").state_count == expected["states"]


def test_bad_formula_raises_the_cli_message(cli):
    with pytest.raises(couplet.Error) as caught:
        couplet.translate("G (a")
    assert "column 5: missing ')'" in str(caught.value)
    assert cli.run("translate", "G (a").stderr == f"couplet translate: {caught.value}\n"
