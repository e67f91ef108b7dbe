"""The regime map as probabilities (analysis/regimes.py): the map beside the paper's, the cost, the time-step
check, the provisional draws."""
import pytest

from reports import map_tables


def test_dt_check_matches_equal_statistics_and_refuses_a_shifted_onset(monkeypatch):
    from analysis import regimes as dt_check

    def group(onsets, mode="I"):
        return [dict(mode=mode, onset_t0=o, vmax_rate=6e-4 + 1e-6 * i, phi_f=0.181) for i, o in enumerate(onsets)]
    ref = group([350.0, 370.0, 360.0])
    assert dt_check.dt_matches(ref, group([355.0, 365.0]))[0]
    ok, why = dt_check.dt_matches(ref, group([900.0, 950.0]))
    assert not ok and "onset" in why[0]
    ok, why = dt_check.dt_matches(ref + ref, group([355.0, 365.0, 360.0, 362.0], mode="non-failure") * 2)
    assert not ok and any("P(I)" in w for w in why)


def test_the_map_beside_the_papers_counts_its_draws_and_their_agreement(monkeypatch):
    """yade_scripts/regime_map.py paper_map: a frequency's draws pooled over steps and packings, the replicates
    perturbed on the shared start and the comparison rows left out, P(the paper's mode) only where the paper
    states one for a sheared layer (physics/paper.py MODE_BANDS_HZ: I at 1 Hz, III at 1 kHz, none at 20 Hz);
    the failing draws counted in and above the paper's Mode I band; an under-sampled draw listed, not counted."""
    from analysis.regimes import MODES, map_cells
    from reports.map_tables import paper_map

    def draw(protocol, pair, f, mode, tau0=False, **kw):
        return dict(dict(protocol=protocol, pair=pair, frequency=f, mode=mode, tau0=tau0, start="rest",
                         loads="sliding", stop_rule=True, perturb="", dt=0.15, undersampled=False), **kw)
    rs = [draw("dry", "", 1, "I"), draw("dry", "", 1, "non-failure", dt=0.3, perturb="hold"),
          draw("dry", "", 1, "I", perturb="cycle"), draw("dry", "", 1, "I", start="ramp"),
          draw("dry", "", 1, "I", loads="first slip"), draw("dry", "", 1, "I", stop_rule=False),
          draw("dry", "", 20, "I"), draw("wet", "i", 1000, "III"), draw("wet", "i", 1000, "I", tau0=True),
          draw("dry", "", 1, "non-failure", undersampled=True)]
    head, _, one, twenty, kilo, agree, sparse, low, high = paper_map(rs)
    assert head == "| f [Hz] | paper (Sec. 3.1) | dry | wet (i) | wet (i), tau = 0 |"
    assert one == "| 1 | I | 1 nf, 1 I; P = 0.50 [0.09, 0.91] | - | - |"
    assert twenty == "| 20 | - | 1 I | - | - |"                       # the paper states no mode at 20 Hz
    assert kilo == "| 1000 | III | - | 1 III; P = 1.00 [0.21, 1.00] | 1 I |"
    assert agree == "| all | agree with the paper | 1 of 2 | 1 of 1 | - |"
    assert sparse == "| - | under-sampled, not counted (run again) | 1 Hz: 1 nf | - | - |"   # study/entries.py
    assert low == "| 1 | fail, in the paper's Mode I band | 1 of 2 | - | - |"         # any mode but non-failure
    assert high == "| 20-1000 | fail, above it | 1 of 1 | 1 of 1 | 1 of 1 |"
    cells = {(c["protocol"], c["tau0"], c["frequency"], c["mode"]): c for c in map_cells(rs)}   # regime_map.csv
    assert len(cells) == 4 * len(MODES)                       # every mode of each (forcing, frequency), zeros too
    one = cells[("dry", False, 1, "I")]
    assert (one["paper_mode"], one["draws"], one["count"], one["p"]) == ("I", 2, 1, 0.5)
    assert abs(one["ci_lo"] - 0.0945) < 1e-3 and abs(one["ci_hi"] - 0.9055) < 1e-3        # Wilson, n = 2
    assert cells[("wet", True, 1000, "I")]["paper_mode"] == "" and cells[("dry", False, 20, "I")]["paper_mode"] == ""


def test_the_map_marks_a_mode_i_the_stop_rule_ended_in_a_slide(monkeypatch):
    """A Mode I draw stopped in a slide (summary slide_at_stop) is provisional in its cell unless the same
    draw run through without the stop rule (a shakedown row) is Mode I too; run through to another mode,
    the cell says which; a run-through with another onset is another draw (a wet start made again on another
    CPU) and decides nothing. The run-through rows are not draws of the map."""
    from reports.map_tables import paper_map

    def draw(f, mode, packing, **kw):
        return dict(dict(protocol="dry", pair="", frequency=f, mode=mode, tau0=False, start="rest", loads="sliding",
                         stop_rule=True, perturb="", dt=0.15, undersampled=False, mean=0.8, packing=packing,
                         replicate=0, slide_at_stop=False, onset_cycles=0.7), **kw)
    rs = [draw(1, "I", 1, slide_at_stop=True), draw(1, "I", 2), draw(1, "I", 1, stop_rule=False, onset_cycles=0.8),
          draw(100, "I", 1, slide_at_stop=True), draw(100, "I", 1, stop_rule=False),             # decided: I
          draw(100, "I", 2, slide_at_stop=True), draw(100, "II", 2, stop_rule=False)]
    _, _, one, hundred = paper_map(rs)[:4]
    assert one == "| 1 | I | 2 I (1 I provisional); P = 1.00 [0.34, 1.00] |"     # its run-through: another draw
    assert hundred == "| 100 | non-failure | 2 I (1 I run through: II); P = 0.00 [0.00, 0.66] |"


def test_the_cost_counts_each_making_of_a_start_once_and_splits_study_replicates_comparisons(monkeypatch):
    """Two runs on one start made once: one making; the same start made again on another machine (its
    seconds differ): a second making, under the table of its first run; a making only a superseded record
    had (collect_results.py carries it) still counts. Tables fall into the study, the replicates
    (reported on top, issue 10) and the comparisons."""
    from analysis import regimes
    nan = float("nan")

    def row(start, hold, seconds, tables, superseded=()):
        a = dict(start_state=start, hold_seconds=hold, superseded_makings=[list(m) for m in superseded])
        return dict(seconds=seconds, tables=tables, makings=regimes.makings_of(a))
    rs = [row("a", 60.0, 3600.0, ["paper_dry.table"]),
          row("a", 60.0, 1800.0, ["paper_dry.table", "paper_literal.table"]),
          row("a", 240.0, 7200.0, ["paper_replicates.table"]),
          row("b", nan, nan, ["paper_tau0.table"]),
          row("c", 30.0, 900.0, ["paper_wet_i.table"], superseded=[("c", 45.0)])]   # its old start: elsewhere
    assert len(map_tables.start_makings(rs)) == 5
    costs = map_tables.cost_by_table(rs, [])                 # no thresholds runs here
    assert costs["paper_dry.table"] == [2, 5400.0, 1, 60.0]
    assert costs["paper_replicates.table"] == [1, 7200.0, 1, 240.0]
    assert costs["paper_tau0.table"] == [1, 0.0, 1, 0.0]                      # no recorded cost: nothing added
    assert costs["paper_wet_i.table"] == [1, 900.0, 2, 75.0]
    assert [map_tables.part_of(t) for t in ("paper_dry.table", "paper_thresholds.table", "paper_replicates.table",
                                         "paper_literal.table", "paper_dtcheck.table")] == \
        ["study", "study", "replicates", "comparison", "comparison"]


def test_the_provisional_table_names_a_run_through_that_is_another_draw(monkeypatch, capsys):
    """A run-through with the stopped draw's row keys but another onset (resumed from a checkpoint before its
    onset, or its start made on another CPU) is reported beside it as another draw, not as its mode."""
    from analysis.regimes import other_draw_through, run_through
    from reports.map_tables import stopped_in_slide

    def draw(**kw):
        return dict(dict(protocol="wet", pair="i", frequency=0.5, mode="I", tau0=False, start="rest", perturb="",
                         dt=0.3, mean=0.2414, packing=1, replicate=0, stop_rule=True, slide_at_stop=True,
                         onset_cycles=0.685, late_slide_cycles=2.67, cycles=2.69, slip_cycles=1,
                         record="results/paper/x.npz"), **kw)
    stopped, other = draw(), draw(stop_rule=False, slide_at_stop=False, onset_cycles=0.592, cycles=4.0, slip_cycles=2)
    assert run_through([stopped, other], stopped) is None and other_draw_through([stopped, other], stopped) is other
    line = [x for x in stopped_in_slide([stopped, other]) if "x.npz" in x][0]
    assert "not run; another draw (onset 0.592) run through: I, 2 / 4" in line


def test_the_second_reading_leaves_out_the_first_cycle_only():
    """steady_outcome: a first-cycle slip alone is non-failure, a slip in cycle 2 or later keeps the mode, a
    mean-load slide stays one, a run of under two complete cycles cannot tell."""
    from analysis.regimes import steady_outcome
    from analysis.failure import MEAN_LOAD_SLIDE
    base = dict(mode="I", cycles=2.6, last_slip_cycle=1)
    assert steady_outcome(base) == "non-failure"
    assert steady_outcome(dict(base, last_slip_cycle=2)) == "I"
    assert steady_outcome(dict(base, mode="III", last_slip_cycle=5, cycles=40.0)) == "III"
    assert steady_outcome(dict(base, mode="non-failure", last_slip_cycle=0)) == "non-failure"
    assert steady_outcome(dict(base, mode=MEAN_LOAD_SLIDE, cycles=None, last_slip_cycle=None)) == MEAN_LOAD_SLIDE
    assert steady_outcome(dict(base, cycles=1.5)) is None


def test_thickness_cells_count_draws_modes_and_clocks():
    """analysis/thickness.py cells: per h and f, P(fail) counts every mode but non-failure, P(III) Mode III, the
    clocks f zeta_v and f h/c are the products they say."""
    from analysis.thickness import cells, zeta_by_h
    base = dict(protocol="dry", tau0=False, vmax_rate=1e-3, first_cycle_vmax=2e-4, cycles=10.0, last_slip_cycle=5)
    rows = [dict(base, h_over_d=16.0, frequency=100.0, mode=m) for m in ("I", "III", "non-failure", "III")]
    rows.append(dict(base, h_over_d=16.0, frequency=100.0, mode="I", protocol="wet"))        # not dry: left out
    (c,) = cells(rows, {16: 150.0}, 4e-6, 0.01, 1600.0)
    assert c["draws"] == 4 and c["p_fail"] == 0.75 and c["p_III"] == 0.5 and c["p_after_first"] == 0.75
    assert c["p_fail_lo"] < 0.75 < c["p_fail_hi"]
    assert c["f_zeta_v"] == pytest.approx(100 * 150 * 4e-6) and c["f_h_over_c"] == pytest.approx(100 * 0.16 / 1600)
    z = zeta_by_h([dict(h_over_d=16, zeta_v_t0=50.0, zeta_v_lo=-10.0, zeta_v_hi=110.0, zeta_v_relax_t0=150.0,
                        zeta_v_relax_lo=100.0, zeta_v_relax_hi=200.0)])
    assert z == {16: 150.0}                 # the lag's interval holds zero: the relaxation's reading is taken


@pytest.mark.records
def test_results_thickness_regime_map_csv_is_what_the_records_give_now():
    from study.entries import records_only
    from study.thickness_series import CSV, csv_text, series_cells
    with records_only():
        text = csv_text(series_cells())
    with open(CSV) as f:
        assert f.read() == text, "results/thickness/regime_map.csv is stale: /usr/bin/python3 yade_scripts/clock_results.py"
