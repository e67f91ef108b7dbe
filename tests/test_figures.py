"""Every figure script renders from tiny runs made here (short, so only the plumbing is checked)."""
import os
import sys

import pytest

from tests.conftest import ROOT, run_tiny, tiny_params

FIG_DIR = os.path.join(ROOT, "figures")
QUICK = dict(forcing__ramp_t0=100.0, forcing__cycles=1.0, output__stress_profiles=True)


def cyc(work, proto, f, name, **over):
    p = tiny_params()
    steps_per_period = 1.0 / (f * p.time_scale) / p.dt
    if steps_per_period < 60:                      # as yade_scripts/make_sweeps.py does for the sweeps
        over["numerics__dt_over_tcrit"] = round(p.numerics.dt_over_tcrit * steps_per_period / 60, 5)
    run_tiny(work, [proto], name, forcing__frequency=f, **dict(QUICK, **over))


@pytest.fixture(scope="module")
def figure_runs(work_dir, tiny_packing):
    work = os.path.join(work_dir, "figruns")
    over = dict(output__dir=os.path.join(work, "runs"))
    for f in (1.0, 10.0, 100.0, 1000.0, 10000.0):
        cyc(work, "dry_cyclic.toml", f, "dry_%g" % f, **over)
        cyc(work, "wet_cyclic.toml", f, "wet_%g" % f, **over)
    for f in (1.0, 10.0, 100.0, 1000.0):
        cyc(work, "wet_cyclic.toml", f, "tau0_%g" % f, load__tau_over_sigma0=0.0, **over)
    cyc(work, "wet_cyclic_pair2.toml", 1.0, "wet2_1", **over)
    run_tiny(work, ["wet_injection.toml"], "inj", output__stress_profiles=True, **over)
    return os.path.join(work, "runs")


def test_all_figures_render(figure_runs, monkeypatch):
    monkeypatch.setenv("GOUGE_RUNS", figure_runs)
    monkeypatch.syspath_prepend(FIG_DIR)
    import make_all
    assert make_all.main("tiny") == 0
    for name in make_all.FIGURES:
        assert os.path.getsize(os.path.join(FIG_DIR, "out", "%s_tiny.png" % name)) > 10000
