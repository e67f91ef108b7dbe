"""The draws of a study that figures and reports read (study/draws.py) and their summaries."""


def test_fig7_takes_a_twin_only_on_the_same_trajectory(monkeypatch):
    """A run-through twin stands in for a study row only with the same hold, onset and first-cycle rate."""
    from analysis.summary import same_trajectory
    m = dict(hold_t0=1833.6477761560513, t_fail=0.0123, first_cycle_vmax=1.736e-4)
    assert same_trajectory(m, dict(m))
    assert same_trajectory(dict(m, t_fail=None), dict(m, t_fail=None))
    assert not same_trajectory(m, dict(m, hold_t0=2993.9))          # the wet start re-made: another draw
    assert not same_trajectory(m, dict(m, t_fail=None))


def test_fig2_draws_the_papers_loads_pair_only_when_both_rows_are_run(monkeypatch):
    """The literal-load pair gets its own panel, first, once its dry and wet 1 Hz rows are both there; the
    study's pair always; a literal row never pairs with a study row."""
    from study import draws as fig2_delay

    import os
    from study.draws import Draw
    from configs import ROOT, load_params

    def run(kind, mean, table, amp=0.07):
        proto = "dry_cyclic.toml" if kind == "cyclic_sigma" else "wet_cyclic.toml"
        p = load_params([os.path.join(ROOT, "configs", proto)], {"preset": "paper", "forcing.frequency": 1.0,
                        "forcing.mean_over_sigma0": mean, "forcing.amplitude_over_sigma0": amp}, physics_checks=False)
        return Draw("%s_%s_%s" % (kind, mean, table), p, [table])
    study = [run("cyclic_sigma", 0.80, "paper_dry.table"), run("cyclic_pressure", 0.24, "paper_wet_i.table")]
    lit_dry = run("cyclic_sigma", 0.75, "paper_literal.table")
    lit_wet = run("cyclic_pressure", 0.25, "paper_literal.table")
    one = fig2_delay.delay_pairs("paper", runs=study + [lit_dry], study=study)
    assert [(lab, d, w) for lab, d, w in one] == [("the study's loads", study[0].path, study[1].path)]
    both = fig2_delay.delay_pairs("paper", runs=study + [lit_dry, lit_wet], study=study)
    assert [lab for lab, _, _ in both] == ["the paper's loads", "the study's loads"]
    assert both[0][1:] == (lit_dry.path, lit_wet.path) and both[1][1:] == (study[0].path, study[1].path)
