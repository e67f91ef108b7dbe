"""Every figure script renders from a tiny study made here (short runs, so only the plumbing is checked),
draws only the study's runs, and make_all fails when a figure cannot be drawn."""
import os
import sys

import pytest

from tests.conftest import ROOT, tiny_params

FIG_DIR = os.path.join(ROOT, "figures")
FIGURES = ("fig1_forcing", "fig2_delay", "fig3_modes", "fig4_vmax", "fig5_porosity", "fig6_phase_space",
           "fig7_momentum_time", "fig8_momentum_freq", "fig9_shear")     # the paper's nine (figures/make_all.py)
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
    from study.entries import entries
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
    import subprocess
    out = subprocess.run([sys.executable, os.path.join(FIG_DIR, "make_all.py"), "preset=tiny"], capture_output=True,
                         text=True, env=dict(os.environ))
    assert out.returncode == 0, out.stdout + out.stderr
    for name in FIGURES:
        assert os.path.getsize(str(tmp_path / ("%s_tiny.png" % name))) > 10000
        used = open(str(tmp_path / ("%s_tiny.runs.txt" % name))).read().split()
        assert used and all(os.path.join(work, "runs") in os.path.join(ROOT, u) or u.startswith(work) or
                            os.path.abspath(os.path.join(ROOT, u)).startswith(work) for u in used)


def test_a_figure_draws_what_exists_says_what_is_missing_and_make_all_fails_only_for_runs_to_make(figure_study,
                                                                                                  monkeypatch, tmp_path):
    """Without the tau = 0 table, Fig. 9 is drawn from its sheared runs and names the missing ones on itself and in
    its runs list (why: not recorded, what to run): make_all succeeds. Without the wet tables too, Fig. 9 has
    nothing to draw: make_all fails, saying what to run, and removes the figure's stale PNG."""
    import subprocess
    tables, work = figure_study
    monkeypatch.setenv("GOUGE_FIG_OUT", str(tmp_path))
    monkeypatch.setenv("GOUGE_RESULTS", os.path.join(work, "results"))

    def make_all(names):
        monkeypatch.setenv("GOUGE_TABLES", ":".join(t for t in tables if not any(n in t for n in names)))
        return subprocess.run([sys.executable, os.path.join(FIG_DIR, "make_all.py"), "preset=tiny"],
                              capture_output=True, text=True, env=dict(os.environ))
    out = make_all(["tau0"])
    assert out.returncode == 0 and "fig9_shear_tiny: drawn without tau=0 1 Hz (not recorded" in out.stdout
    listed = open(str(tmp_path / "fig9_shear_tiny.runs.txt")).read()
    assert "# not drawn: tau=0 1000 Hz (not recorded: yade_scripts/sweep_status.py preset=tiny" in listed
    (tmp_path / "fig9_shear_tiny.png").write_bytes(b"stale")
    out = make_all(["tau0", "wet_i", "wet_ii", "injection"])
    assert out.returncode == 1 and "fig9_shear: not drawn, nothing to draw" in out.stdout
    assert "sweep_status.py preset=tiny: what to run" in out.stdout
    assert not (tmp_path / "fig9_shear_tiny.png").exists()


@pytest.mark.parametrize("script, option", [("fig_demo.py", "run"), ("fig_accuracy.py", "record")])
def test_single_file_figures_name_a_missing_input_in_one_line(script, option, tmp_path):
    import subprocess
    missing, out = str(tmp_path / "absent"), str(tmp_path / "out.png")
    res = subprocess.run([sys.executable, os.path.join(FIG_DIR, script), "%s=%s" % (option, missing), "out=" + out],
                         capture_output=True, text=True)
    assert res.returncode == 1 and res.stderr.strip() == res.stderr.strip().splitlines()[0]
    assert "%s=%s" % (option, missing) in res.stderr and not os.path.exists(out)


def test_fig2_calls_the_delay_a_slip_delay_only_when_both_runs_fail(monkeypatch):
    """Both Mode I: a slip delay; one non-failure: the lag of the cycles' velocity peaks, with each mode named."""
    monkeypatch.syspath_prepend(FIG_DIR)
    from common import delay_title as title
    both = title("the paper's loads", (0.75, 0.25), ("I", "I"), 120.0, 0.05)
    assert "wet slip delayed by 120 t0 (0.05 T)" in both and "dry Mode I, wet Mode I" in both
    one = title("the paper's loads", (0.75, 0.25), ("I", "non-failure"), -40.0, -0.02)
    assert "slip delayed" not in one and "lag of the cycles' peak V: -40 t0 (-0.02 T)" in one
    assert "wet non-failure" in one
    ahead = title("the paper's loads", (0.75, 0.25), ("I", "I"), -9898.0, -0.037)
    assert "wet slip ahead of dry by 9898 t0 (0.04 T)" in ahead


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


