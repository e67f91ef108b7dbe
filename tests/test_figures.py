"""Every figure script renders from a tiny study made here (short runs, so only the plumbing is checked),
draws only the study's runs, and make_all fails when a figure cannot be drawn."""
import os
import sys

import pytest

from tests.conftest import ROOT, tiny_params

FIG_DIR = os.path.join(ROOT, "figures")
COLS = "description config preset forcing.frequency forcing.cycles load.tau_over_sigma0 output.dir output.packing_dir numerics.dt_over_tcrit output.stress_profiles forcing.ramp_t0"
RAMP_T0 = 1000.0   # t0, the starts' ramp to the mean load: a tenth of base.toml's, as the starts (dt-specific at
                   # >= 1 kHz) took 3/4 of this fixture's 210 s; only the plumbing is checked here


def _row(desc, proto, f, runs, packs, tau=0.2, cycles=1.0):
    p = tiny_params()
    steps = 1.0 / (f * p.time_scale) / p.dt
    dt = round(p.numerics.dt_over_tcrit * min(1.0, steps / 60), 5)      # as yade_scripts/make_sweeps.py
    return "%s configs/%s tiny %g %g %g %s %s %g true %g" % (desc, proto, f, cycles, tau, runs, packs, dt, RAMP_T0)


@pytest.fixture(scope="module")
def figure_study(work_dir, tiny_packing, tmp_path_factory):
    """Tables of a tiny study, every row run in this process; returns the table paths."""
    from catalog.study import entries
    from engines import runner
    work = str(tmp_path_factory.mktemp("figstudy"))
    runs, packs = os.path.join(work, "runs"), os.path.join(work_dir, "packings")
    rows = {"dry": [], "wet_i": [], "wet_ii": [], "tau0": [], "injection": []}
    for f in (1.0, 10.0, 100.0, 1000.0, 10000.0):
        rows["dry"].append(_row("dry_%g" % f, "dry_cyclic.toml", f, runs, packs))
        rows["wet_i"].append(_row("wet_%g" % f, "wet_cyclic.toml", f, runs, packs))
    for f in (1.0, 10.0, 100.0, 1000.0):
        rows["tau0"].append(_row("tau0_%g" % f, "wet_cyclic.toml", f, runs, packs, tau=0.0))
    rows["wet_ii"].append(_row("wet2_1", "wet_cyclic_pair2.toml", 1.0, runs, packs))
    rows["injection"].append(_row("inj", "wet_injection.toml", 1.0, runs, packs))
    tables = []
    for name, lines in rows.items():
        path = os.path.join(work, "tiny_%s.table" % name)
        with open(path, "w") as fh:
            fh.write(COLS + "\n" + "\n".join(lines) + "\n")
        tables.append(path)
    for e in entries(tables, ROOT):
        runner.run(e.p, ROOT, log=lambda *a: None)
    return tables, work


def test_all_figures_render_from_the_study_only(figure_study, monkeypatch, tmp_path):
    tables, work = figure_study
    monkeypatch.setenv("GOUGE_TABLES", ":".join(tables))
    monkeypatch.setenv("GOUGE_FIG_OUT", str(tmp_path))
    monkeypatch.setenv("GOUGE_RESULTS", os.path.join(work, "results"))
    monkeypatch.syspath_prepend(FIG_DIR)
    import make_all
    assert make_all.main("tiny") == 0
    for name in make_all.FIGURES:
        assert os.path.getsize(str(tmp_path / ("%s_tiny.png" % name))) > 10000
        used = open(str(tmp_path / ("%s_tiny.runs.txt" % name))).read().split()
        assert used and all(os.path.join(work, "runs") in os.path.join(ROOT, u) or u.startswith(work) or
                            os.path.abspath(os.path.join(ROOT, u)).startswith(work) for u in used)


def test_make_all_fails_when_a_figure_cannot_be_drawn(figure_study, monkeypatch, tmp_path):
    tables, work = figure_study
    monkeypatch.setenv("GOUGE_TABLES", ":".join(t for t in tables if "tau0" not in t))   # Fig. 9 lacks its runs
    monkeypatch.setenv("GOUGE_FIG_OUT", str(tmp_path))
    monkeypatch.setenv("GOUGE_RESULTS", os.path.join(work, "results"))
    (tmp_path / "fig9_shear_tiny.png").write_bytes(b"stale")
    import subprocess
    out = subprocess.run([sys.executable, os.path.join(FIG_DIR, "make_all.py"), "preset=tiny"], capture_output=True,
                         text=True, env=dict(os.environ))
    assert out.returncode == 1 and "fig9_shear: not drawn" in out.stdout
    assert not (tmp_path / "fig9_shear_tiny.png").exists()


@pytest.mark.parametrize("script, option", [("fig_demo.py", "run"), ("fig_accuracy.py", "summary")])
def test_single_file_figures_name_a_missing_input_in_one_line(script, option, tmp_path):
    import subprocess
    missing, out = str(tmp_path / "absent"), str(tmp_path / "out.png")
    res = subprocess.run([sys.executable, os.path.join(FIG_DIR, script), "%s=%s" % (option, missing), "out=" + out],
                         capture_output=True, text=True)
    assert res.returncode == 1 and res.stderr.strip() == res.stderr.strip().splitlines()[0]
    assert "%s=%s" % (option, missing) in res.stderr and not os.path.exists(out)


def test_dt_check_matches_equal_statistics_and_refuses_a_shifted_onset(monkeypatch):
    monkeypatch.syspath_prepend(FIG_DIR)
    import dt_check

    def group(onsets, mode="I"):
        return [dict(mode=mode, onset_t0=o, vmax_rate=6e-4 + 1e-6 * i, phi_f=0.181) for i, o in enumerate(onsets)]
    ref = group([350.0, 370.0, 360.0])
    assert dt_check.matches(ref, group([355.0, 365.0]))[0]
    ok, why = dt_check.matches(ref, group([900.0, 950.0]))
    assert not ok and "onset" in why[0]
    ok, why = dt_check.matches(ref + ref, group([355.0, 365.0, 360.0, 362.0], mode="non-failure") * 2)
    assert not ok and any("P(I)" in w for w in why)


def test_results_doc_tables_are_replaced_and_a_missing_one_named(monkeypatch):
    """figures/update_results_doc.py swaps the cost line and each table by its header, prose untouched."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from update_results_doc import HEADERS, DocError, replace_tables
    doc = ["# Results", "cost: of another study", "cost: old", "prose before"]
    out = ["wrote x", "cost: 9 CPU-hours"]
    for k, head in enumerate(HEADERS):
        doc += [head + " old |", "|---|", "| old row |", "", "prose %d" % k]
        out += ["", head + " new |", "|---|", "| new row %d |" % k, "| another |"]
    new = replace_tables(doc, out)
    assert new[1:3] == ["cost: of another study", "cost: 9 CPU-hours"] and "prose before" in new and "prose 2" in new
    assert sum(line.startswith("| old") for line in new) == 0 and "| new row 1 |" in new
    assert new.count("| another |") == len(HEADERS)
    with pytest.raises(DocError, match="regimes.py output"):
        replace_tables(doc, out[:2])


def test_the_map_beside_the_papers_counts_its_draws_and_their_agreement(monkeypatch):
    """figures/regimes.py paper_map: a frequency's draws pooled over steps and packings, the replicates
    perturbed on the shared start and the comparison rows left out, P(the paper's mode) only where the paper
    states one for a sheared layer (physics/paper.py MODE_BANDS_HZ: I at 1 Hz, III at 1 kHz, none at 20 Hz);
    the failing draws counted in and above the paper's Mode I band; an under-sampled draw listed, not counted."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from regimes import MODES, map_cells, paper_map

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
    assert sparse == "| - | under-sampled, not counted (run again) | 1 Hz: 1 nf | - | - |"   # catalog/study.py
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
    monkeypatch.syspath_prepend(FIG_DIR)
    from regimes import paper_map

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
    monkeypatch.syspath_prepend(FIG_DIR)
    import regimes
    monkeypatch.setattr(regimes, "index", lambda preset, replicates=False: [])     # no thresholds runs here
    nan = float("nan")

    def row(start, hold, seconds, tables, superseded=()):
        a = dict(start_state=start, hold_seconds=hold, superseded_makings=[list(m) for m in superseded])
        return dict(seconds=seconds, tables=tables, makings=regimes._makings(a))
    rs = [row("a", 60.0, 3600.0, ["paper_dry.table"]),
          row("a", 60.0, 1800.0, ["paper_dry.table", "paper_literal.table"]),
          row("a", 240.0, 7200.0, ["paper_replicates.table"]),
          row("b", nan, nan, ["paper_tau0.table"]),
          row("c", 30.0, 900.0, ["paper_wet_i.table"], superseded=[("c", 45.0)])]   # its old start: elsewhere
    assert len(regimes.start_makings(rs)) == 5
    costs = regimes.cost_by_table("paper", rs)
    assert costs["paper_dry.table"] == [2, 5400.0, 1, 60.0]
    assert costs["paper_replicates.table"] == [1, 7200.0, 1, 240.0]
    assert costs["paper_tau0.table"] == [1, 0.0, 1, 0.0]                      # no recorded cost: nothing added
    assert costs["paper_wet_i.table"] == [1, 900.0, 2, 75.0]
    assert [regimes.part_of(t) for t in ("paper_dry.table", "paper_thresholds.table", "paper_replicates.table",
                                         "paper_literal.table", "paper_dtcheck.table")] == \
        ["study", "study", "replicates", "comparison", "comparison"]


def test_fig7_takes_a_twin_only_on_the_same_trajectory(monkeypatch):
    """A run-through twin stands in for a study row only with the same hold, onset and first-cycle rate."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from fig7_momentum_time import same_trajectory
    m = dict(hold_t0=1833.6477761560513, t_fail=0.0123, first_cycle_vmax=1.736e-4)
    assert same_trajectory(m, dict(m))
    assert same_trajectory(dict(m, t_fail=None), dict(m, t_fail=None))
    assert not same_trajectory(m, dict(m, hold_t0=2993.9))          # the wet start re-made: another draw
    assert not same_trajectory(m, dict(m, t_fail=None))


def test_fig2_draws_the_papers_loads_pair_only_when_both_rows_are_run(monkeypatch):
    """The literal-load pair gets its own panel, first, once its dry and wet 1 Hz rows are both there; the
    study's pair always; a literal row never pairs with a study row."""
    monkeypatch.syspath_prepend(FIG_DIR)
    import fig2_delay

    def run(kind, mean, table, amp=0.07):
        return ("%s_%s_%s" % (kind, mean, table), {"forcing.kind": kind, "preset": "paper", "load.tau_over_sigma0": 0.2,
                "forcing.frequency": 1.0, "forcing.amplitude_over_sigma0": amp, "forcing.mean_over_sigma0": mean,
                "layer.seed": 1, "start.replicate": 0, "study_tables": [table]})
    study = [run("cyclic_sigma", 0.80, "paper_dry.table"), run("cyclic_pressure", 0.24, "paper_wet_i.table")]
    lit_dry = run("cyclic_sigma", 0.75, "paper_literal.table")
    lit_wet = run("cyclic_pressure", 0.25, "paper_literal.table")
    one = fig2_delay.pairs("paper", runs=study + [lit_dry], study=study)
    assert [(lab, d, w) for lab, d, w in one] == [("the study's loads", study[0][0], study[1][0])]
    both = fig2_delay.pairs("paper", runs=study + [lit_dry, lit_wet], study=study)
    assert [lab for lab, _, _ in both] == ["the paper's loads", "the study's loads"]
    assert both[0][1:] == (lit_dry[0], lit_wet[0]) and both[1][1:] == (study[0][0], study[1][0])


def test_pressure_lag_reads_the_ramp_rate_from_the_run_and_the_skeleton_from_the_rows(monkeypatch):
    """A synthetic wet ramp (base at 2e7 Pa/s, top 1e5 Pa behind, uniform rows): measured lag 0.01 sigma0;
    rows with beta phi alone give Table 1's estimate; rows that dilate by dphi give the skeleton's storage
    dphi / ((1 - phi) dP) over beta phi. At the onset of sliding, sigma'_n by the base, mean and top pressure."""
    import numpy as np
    monkeypatch.syspath_prepend(FIG_DIR)
    import pressure_lag
    s0, r, beta, eta, k = 1e7, 2e7, 1e-9, 1e-3, 1e-11
    attrs = dict(config={"load.sigma0": s0, "fluid.beta": beta, "fluid.eta": eta, "fluid.k_mean": k}, phi0=0.18)
    t = np.linspace(0.0, 0.2, 2001)
    s = dict(t=t, P_base=r * t, P_top=r * t - 1e5)
    tp = np.linspace(0.0, 0.2, 201)
    rows = np.full((tp.size, 24), 0.18)
    prof = dict(t=tp, phi_grid=rows[:, :, None], grid_dy=np.full(tp.size, 0.02))
    measured, table1, rows_lag, skel_lag, ratio = pressure_lag.lags(attrs, s, prof, 0.16)
    assert abs(measured - 0.01) < 1e-9 and abs(table1 - r * 0.46 ** 2 * beta * 0.18 * eta / (2 * k) / s0) < 1e-12
    assert abs(rows_lag / table1 - 1) < 1e-9 and abs(skel_lag / rows_lag - 1) < 1e-9 and ratio == 0
    dilating = dict(prof, phi_grid=(0.18 + 2e-3 * tp[:, None] / 0.2 + 0 * rows)[:, :, None])   # dphi = 1e-2/s
    ratio = pressure_lag.lags(attrs, s, dilating, 0.16)[4]
    phi_mid = 0.18 + 2e-3 * 0.06 / 0.2
    assert abs(ratio - 1e-2 / ((1 - phi_mid) * r) / (beta * phi_mid)) / ratio < 2e-3
    s.update(sigma_n=np.full_like(t, s0), P_mean=r * t - 5e4)
    assert np.allclose(pressure_lag.at_sliding(attrs, s, 0.7), (0.7, 0.705, 0.71), atol=2e-3)
    # a cycle: the top carries 0.4 of the base's swing, 1.1 rad behind; the storage that a column would need
    from physics.fluid import column_response, diffusivity
    T = 0.01
    tc = np.arange(0.0, 0.1, T / 50)
    cyc = dict(t=tc, P_base=3e6 + 7e5 * np.sin(2 * np.pi * tc / T), P_top=3e6 + 2.8e5 * np.sin(2 * np.pi * tc / T - 1.1))
    ratio, n = pressure_lag.penetration(dict(period=T, ramp_time=0.0), cyc)
    assert n == 9 and abs(abs(ratio) - 0.4) < 5e-3 and abs(np.angle(ratio) + 1.1) < 5e-3
    sparse = {key: v[::10] for key, v in cyc.items()}                        # 5 samples a period: too few
    assert pressure_lag.penetration(dict(period=T, ramp_time=0.0), sparse) is None
    cyc_attrs = dict(attrs, period=T, h0=0.46)
    want = column_response(2 * np.pi / T, 0.46, diffusivity(k, beta, eta, 0.18) / 2.0)     # storage 2 beta phi
    assert np.allclose(pressure_lag.storage_fits(want, cyc_attrs), 2.0, rtol=3e-3)
    lossy = column_response(2 * np.pi / T, 0.46, diffusivity(k, beta, eta, 0.18) / (2.0 - 0.6j))
    assert abs(pressure_lag.complex_storage(lossy, cyc_attrs) - (2.0 - 0.6j)) < 1e-6


def test_slides_table_reads_the_load_at_slide_and_arrest(monkeypatch):
    """A wall that slides while sigma'_n = 0.75 + 0.07 sin(2 pi t/T) is below 0.72 (phases 0.571-0.929): the
    table's slide starts and arrests at those loads (within one 1e-3 T window), and lasts 0.359 T."""
    import numpy as np
    monkeypatch.syspath_prepend(FIG_DIR)
    import slides_table
    T, t0, vstar, sigma0 = 1.0, 1e-5, 1.0, 1e7
    t = np.arange(0.0, 1.0, 1e-4)
    sig = 0.75 + 0.07 * np.sin(2 * np.pi * t / T)
    x = np.cumsum(np.where(sig < 0.72, 1e-2, 0.0)) * 1e-4                     # slides at 1e-2 V* below 0.72
    attrs = dict(config={"load.sigma0": sigma0, "failure.velocity_over_vstar": 1e-4, "failure.window_t0": 100.0,
                         "forcing.kind": "cyclic_sigma"}, vstar=vstar, period=T, ramp_time=0.0, t0=t0)
    rows = slides_table.slide_rows(attrs, dict(t=t, x_top=x, sigma_eff_target=sig * sigma0))
    assert len(rows) == 1
    start, s0, s1, dur, vmax = rows[0]
    assert abs(s0 - 0.72) < 2e-3 and abs(s1 - 0.72) < 5e-3 and abs(dur - 0.359) < 3e-3 and abs(vmax - 1e-2) < 1e-3


def test_tau0_drift_tells_a_lasting_drift_from_a_one_window_step(monkeypatch):
    """A wall creeping at 3e-4 V* reads 3e-4 V* over every window and its drift in d; a single step of
    3e-4 d inside one period reads step/(k T V*) over W = k T: above v_th at W = T, below at W = 10 T.
    A window longer than the forcing gives None. The block table puts the step in its block."""
    import numpy as np
    monkeypatch.syspath_prepend(FIG_DIR)
    import tau0_drift
    T, t0, vstar = 3.0, 1.0, 1.0                          # d = V* t0 = 1
    t = np.arange(0.0, 200 * T, T / 6)
    attrs = dict(config={}, vstar=vstar, period=T, ramp_time=0.0, t0=t0)
    drift, per_period, peaks, _ = tau0_drift.drift_row(attrs, dict(t=t, x_top=-3e-4 * t), windows=(1, 10, 100, 300))
    assert abs(drift + 3e-4 * t[-1]) < 1e-12 and abs(per_period - 6) < 1e-9
    assert np.allclose(peaks[:3], 3e-4) and peaks[3] is None
    step = np.where(t >= 100 * T + 1.0, 3e-4, 0.0)
    _, _, peaks, at = tau0_drift.drift_row(attrs, dict(t=t, x_top=step), windows=(1, 10))
    assert abs(peaks[0] - 1e-4) < 1e-12 and abs(peaks[1] - 1e-5) < 1e-12 and 100 <= at[0] <= 101
    ones = np.ones_like(t)
    rows = tau0_drift.blocks(attrs, dict(t=t, x_top=step, phi=0.19 * ones, n_contacts=300 * ones, e_kin=ones), 50)
    assert [r[0] for r in rows] == [0, 50, 100, 150]
    assert [round(r[1] / 3e-4, 9) for r in rows] == [0, 0, 1, 0] and np.allclose(rows[2][2:], (0.19, 300.0, 1.0))


def test_stress_swing_profile_is_over_the_imposed_amplitude_before_failure_or_the_end(monkeypatch):
    """Slabs swinging 2x, 1x the imposed 0.07 sigma0 in the 3 periods before the onset read 2 and 1; with
    no onset (t_fail NaN, as records store it) the window is the last 3 periods."""
    import numpy as np
    monkeypatch.syspath_prepend(FIG_DIR)
    import fig_stress_swing
    T, sigma0 = 1.0, 1e7
    t = np.linspace(0.0, 10.0, 1001)
    late = np.where(t > 7.0, 3.0, 1.0)                                      # the swing triples after t = 7
    sig = sigma0 * (0.8 + 0.07 * np.outer(np.sin(2 * np.pi * t) * late, [2.0, 1.0]))
    prof = dict(t=t, sigma_yy=sig, y_centre=np.tile([0.1, 0.3], (t.size, 1)))
    attrs = dict(config={"forcing.amplitude_over_sigma0": 0.07, "load.sigma0": sigma0}, period=T, t_fail=6.0)
    y, r, n = fig_stress_swing.swing_profile(attrs, prof)
    assert np.allclose(y, [0.0, 1.0]) and np.allclose(r, [2.0, 1.0], rtol=1e-3) and n == 301
    attrs["t_fail"] = float("nan")
    assert np.allclose(fig_stress_swing.swing_profile(attrs, prof)[1], [6.0, 3.0], rtol=1e-3)


def test_damped_column_reads_its_q_from_the_profile_and_the_dashpot_q_from_the_contact_law(monkeypatch):
    """A profile of a column with Q = 1.6 at 1 kHz gives Q = 1.6; the dashpot's Q is 1/(omega sqrt(2) zeta t0)
    (cn = 2 zeta sqrt(kn m/2), kn = E d, t0 = sqrt(m/kn): physics/contact.py) for the config's grains."""
    import numpy as np
    from analysis.momentum import column_profile
    monkeypatch.syspath_prepend(FIG_DIR)
    import fig_stress_swing
    p = tiny_params()
    period, h, y_bottom = 1e-3, 0.47, 0.02
    y = y_bottom + np.linspace(0.01, 0.46, 23)
    z = column_profile(y - y_bottom, h, 2 * np.pi / period, 1800.0, 1.6)
    attrs = dict(config=p.flat, preset=p.preset, period=period, h0=h, y_bottom=y_bottom)
    c, q, rms, q_dash = fig_stress_swing.damped_column(attrs, dict(y_centre=[y]), np.abs(z), -np.angle(z))
    assert c == pytest.approx(1800.0, rel=1e-3) and q == pytest.approx(1.6, rel=1e-2)
    assert q_dash == pytest.approx(period / (2 * np.pi * np.sqrt(2.0) * p.damping_ratio * p.t0), rel=1e-9)


def test_the_steady_window_reads_a_resonant_column_the_first_cycles_do_not(monkeypatch):
    """A column with Q = 10 at 1 kHz whose resonance builds up from the imposed swing over the first cycle
    (envelope 1 - exp(-t / 0.5 T)): over steady_window (from STEADY_SKIP_CYCLES periods on) the fit gives
    Q = 10; over the first 1.3 cycles (the pre-failure window of a run failing in its second cycle) it reads
    the build-up as a much lower Q."""
    import numpy as np
    from analysis.momentum import column_profile, stress_wave
    monkeypatch.syspath_prepend(FIG_DIR)
    import fig_stress_swing
    p = tiny_params()
    period, h, y_bottom, ramp = 1e-3, 0.47, 0.0, 0.0
    w, s = 2 * np.pi / period, np.linspace(0.01, 0.46, 23)
    z = column_profile(s, h, w, 1700.0, 10.0)
    t = np.linspace(0.0, 12 * period, 12 * 40 + 1)
    build = 1.0 - np.exp(-t / (0.5 * period))
    zt = z[-1] + np.outer(build, z - z[-1])                     # the top swings from the start, the rest builds up
    sig = 8e6 + 7e5 * np.real(zt * np.exp(1j * w * t)[:, None])
    prof = dict(t=t, sigma_yy=sig, y_centre=np.tile(s, (t.size, 1)))
    attrs = dict(config=p.flat, preset=p.preset, period=period, h0=h, y_bottom=y_bottom, ramp_time=ramp)
    win = fig_stress_swing.steady_window(attrs, prof)
    assert win == pytest.approx((fig_stress_swing.STEADY_SKIP_CYCLES * period, 12 * period))
    amp, ph, _ = stress_wave(t, sig, s, period, *win)
    assert fig_stress_swing.damped_column(attrs, prof | dict(y_centre=[s]), amp, ph)[1] == pytest.approx(10.0, rel=0.05)
    amp, ph, _ = stress_wave(t, sig, s, period, 0.0, 1.3 * period)
    assert fig_stress_swing.damped_column(attrs, prof | dict(y_centre=[s]), amp, ph)[1] < 6.0
    assert fig_stress_swing.steady_window(attrs, dict(t=t[t < 1.5 * period])) is None


def test_fig2_calls_the_delay_a_slip_delay_only_when_both_runs_fail(monkeypatch):
    """Both Mode I: a slip delay; one non-failure: the lag of the cycles' velocity peaks, with each mode named."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from fig2_delay import title
    both = title("the paper's loads", (0.75, 0.25), ("I", "I"), 120.0, 0.05)
    assert "wet slip delayed by 120 t0 (0.05 T)" in both and "dry Mode I, wet Mode I" in both
    one = title("the paper's loads", (0.75, 0.25), ("I", "non-failure"), -40.0, -0.02)
    assert "slip delayed" not in one and "lag of the cycles' peak V: -40 t0 (-0.02 T)" in one
    assert "wet non-failure" in one
    ahead = title("the paper's loads", (0.75, 0.25), ("I", "I"), -9898.0, -0.037)
    assert "wet slip ahead of dry by 9898 t0 (0.04 T)" in ahead


def test_sampling_resolution_finds_a_short_slip_only_where_the_samples_resolve_the_window(monkeypatch):
    """figures/sampling_resolution.py: a slip of 0.2 d within 500 t0 reads 2e-4 V* over W = 1000 t0 from
    samples 10 t0 apart, the same within a few % from samples 250 t0 apart, and under half of it from
    samples 2690 t0 apart (the study's 1 Hz sampling before output.max_sample_over_window)."""
    monkeypatch.syspath_prepend(FIG_DIR)
    import numpy as np
    from sampling_resolution import table, thinned_max_rates
    t0, d = 1e-6, 1e-2
    t = np.arange(0, 50000) * 10 * t0                                   # 5e5 t0, a sample every 10 t0
    x = 1e-7 * d * t / t0 + 0.2 * d * np.clip((t / t0 - 200000) / 500, 0, 1)   # creep + a 0.2 d slip
    attrs = dict(t0=t0, vstar=d / t0, period=1.0, config={"failure.window_t0": 1000.0})
    full = thinned_max_rates(t, x, 1000 * t0, 1)[0] / (d / t0)
    assert full == pytest.approx(2e-4, rel=0.01)
    assert min(thinned_max_rates(t, x, 1000 * t0, 25)) / (d / t0) > 0.93 * full
    assert max(thinned_max_rates(t, x, 1000 * t0, 269)) / (d / t0) < 0.5 * full
    rows = table(attrs, dict(t=t, x_top=x))
    assert rows[0].endswith("= 0.0002") and len(rows) == 4 + 10


def test_a_figure_names_the_under_sampled_records_it_draws(monkeypatch, tmp_path):
    """figures/common.save: a record index() found under-sampled is named below the figure's axes and
    marked in its runs list; a figure drawing none of them carries no note."""
    monkeypatch.syspath_prepend(FIG_DIR)
    import common
    monkeypatch.setenv("GOUGE_FIG_OUT", str(tmp_path))
    sparse = os.path.join(ROOT, "results", "x", "cyclic_sigma_x_s1_f1_m0.8_a0.07_0123abcd.npz")
    dense = os.path.join(ROOT, "results", "x", "cyclic_sigma_x_s1_f10_m0.8_a0.07_4567ef01.npz")
    monkeypatch.setattr(common, "UNDERSAMPLED", {sparse})
    notes = []
    for name, used in (("with", [sparse, dense]), ("without", [dense])):
        fig, ax = common.plt.subplots()
        ax.plot([0, 1], [0, 1])
        common.USED[:] = used
        common.save(fig, name)
        notes.append([t.get_text() for t in fig.texts])
        lines = open(str(tmp_path / (name + ".runs.txt"))).read().splitlines()
        assert [ln.split()[0] for ln in lines] == sorted(os.path.relpath(u, ROOT) for u in used)
        assert [common.SPARSE_NOTE in ln for ln in lines] == [u == sparse for u in sorted(used)]
    assert notes[0] == ["%s: cyclic_sigma_x_s1_f1_m0.8_a0.07" % common.SPARSE_NOTE] and notes[1] == []


def test_momentum_closure_reads_a_balanced_layer_as_closed_and_an_unbalanced_one_as_open(monkeypatch):
    """A drained layer whose sigma' + P is uniform closes (residual / largest term ~ 0) over the 3 periods
    before its onset; the same layer with the skeleton's gradient reversed leaves the residual at twice
    the largest term."""
    import numpy as np
    monkeypatch.syspath_prepend(FIG_DIR)
    import momentum_closure
    monkeypatch.setattr(momentum_closure, "summarize", lambda a, s, prof: {"t_fail": 6.0})
    t = np.linspace(0.0, 10.0, 101)
    y = np.tile(np.linspace(0.0, 1.0, 11), (t.size, 1))
    P = np.tile((5.0 - 2.0 * np.linspace(0.0, 1.0, 21))[None, :, None], (t.size, 1, 3)) * (1 + 0.1 * np.sin(t))[:, None, None]
    zero = np.zeros_like(y)
    prof = dict(t=t, y_centre=y, density=zero + 2.0, vx=zero, vy=zero, sigma_yy=1.0 + 2.0 * y * (1 + 0.1 * np.sin(t))[:, None],
                P_grid=P, grid_dy=np.full(t.size, 0.05))
    attrs = dict(config={"grains.E": 1.0, "grains.d": 1.0}, y_bottom=0.0, ramp_time=0.0, period=1.0)
    m = momentum_closure.closure(attrs, None, prof)
    assert m["profiles"] == 30 and m["ratio"] < 1e-9                       # t in (3, 6]: 30 profiles
    m = momentum_closure.closure(attrs, None, dict(prof, sigma_yy=1.0 - 2.0 * y * (1 + 0.1 * np.sin(t))[:, None]))
    assert m["ratio"] == pytest.approx(2.0)


def test_onset_delay_measures_the_wet_delay_and_what_the_layers_lag_leaves(monkeypatch):
    """Synthetic draws: wet onsets 0.2 T after the dry ones, the layer's pressure 0.2 T behind the base: the
    delay is 0.2 T with an interval that excludes 0, none of it left by the layer's own trough; a cluster
    that straddles +-0.5 T (the 1 kHz dry onsets) is one cluster, so its delay is ~0, not ~0.5 T."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from onset_delay import about, circular_mean, peak_table, table, welch
    def draw(protocol, f, phase, lag=float("nan")):
        layer = {k + ref: v for ref in ("mean", "top")
                 for k, v in (("lag_", lag), ("swing_", 0.5), ("phase_", phase - lag))}
        return dict(layer, loads="sliding", protocol=protocol, pair="i" if protocol == "wet" else "",
                    frequency=f, phase_base=phase, phase_peak=phase - 0.01, window=0.37, vmax_rate=1e-4)
    ps = ([draw("dry", 100.0, p) for p in (-0.12, -0.10, -0.08)]
          + [draw("wet", 100.0, p + 0.2, 0.2) for p in (-0.11, -0.10, -0.09)]
          + [draw("dry", 1000.0, p) for p in (0.48, -0.48, 0.49)] + [draw("wet", 1000.0, p) for p in (0.47, -0.49)])
    d, h = welch([-0.12, -0.10, -0.08], [0.09, 0.10, 0.11])
    assert d == pytest.approx(0.2) and 0 < h < 0.2
    assert abs(abs(circular_mean([0.48, -0.48, 0.49])) - 0.497) < 0.01
    assert max(about([0.48, -0.48], 0.49)) - min(about([0.48, -0.48], 0.49)) == pytest.approx(0.04)
    rows = {r.split(" | ")[2]: r.split(" | ") for r in table(ps)[2:]}
    assert rows["100"][5].startswith("+0.200 [") and rows["100"][8].startswith("+0.000 [")
    assert rows["100"][7] == "0.200, 0.50" and rows["100"][10].startswith("+0.000 [")
    lo = float(rows["100"][5].split("[")[1].split(",")[0])
    assert lo > 0
    assert abs(float(rows["1000"][5].split()[0])) < 0.05 and rows["1000"][8] == "-"
    peaks = {r.split(" | ")[2]: r.split(" | ") for r in peak_table(ps)[2:]}
    assert peaks["100"][3] == "0.37" and peaks["100"][5].startswith("+0.200 [")


def test_onset_delay_times_a_burst_by_its_peak_in_the_window_that_crossed(monkeypatch):
    """The onset comes up to a window W after the slip (trailing window): the burst's peak |V| in [t_on - W,
    t_on] is the slip's time; nan where no sample falls in the window."""
    monkeypatch.syspath_prepend(FIG_DIR)
    import numpy as np
    from onset_delay import burst_peak
    attrs = dict(config={"failure.window_t0": 1000.0, "forcing.kind": "cyclic_sigma"}, t0=1e-6, period=0.01,
                 ramp_time=0.0)
    t = np.linspace(0, 0.02, 2001)
    v = 1e-6 + np.exp(-((t - 0.0071) / 2e-4) ** 2) + 2 * np.exp(-((t - 0.0150) / 2e-4) ** 2)   # the later one: bigger
    assert burst_peak(attrs, dict(t=t, vx_top=v), 0.0075) == pytest.approx(0.71, abs=0.002)
    assert np.isnan(burst_peak(attrs, dict(t=t[::1000], vx_top=v[::1000]), 0.0075))


def test_the_provisional_table_names_a_run_through_that_is_another_draw(monkeypatch, capsys):
    """A run-through with the stopped draw's row keys but another onset (resumed from a checkpoint before its
    onset, or its start made on another CPU) is reported beside it as another draw, not as its mode."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from regimes import other_draw_through, run_through, stopped_in_slide

    def draw(**kw):
        return dict(dict(protocol="wet", pair="i", frequency=0.5, mode="I", tau0=False, start="rest", perturb="",
                         dt=0.3, mean=0.2414, packing=1, replicate=0, stop_rule=True, slide_at_stop=True,
                         onset_cycles=0.685, late_slide_cycles=2.67, cycles=2.69, slip_cycles=1,
                         record="results/paper/x.npz"), **kw)
    stopped, other = draw(), draw(stop_rule=False, slide_at_stop=False, onset_cycles=0.592, cycles=4.0, slip_cycles=2)
    assert run_through([stopped, other], stopped) is None and other_draw_through([stopped, other], stopped) is other
    stopped_in_slide([stopped, other])
    line = [x for x in capsys.readouterr().out.splitlines() if "x.npz" in x][0]
    assert "not run; another draw (onset 0.592) run through: I, 2 / 4" in line
