"""Error measures and the stability criterion (analysis/accuracy.py, analysis/stability.py)."""
from tests.study_helpers import full_config
import numpy as np
import pytest

from analysis import accuracy, stability


def test_error_norms_and_stability_checks():
    s = dict(t=np.arange(5.0), t_forcing=np.arange(5.0), vx_top=np.ones(5), phi=np.full(5, 0.2))
    r = dict(s, vx_top=np.full(5, 2.0), phi=np.full(5, 0.21))
    assert accuracy.velocity_error(s, r, 1.0) == pytest.approx((0.5, 1.0))
    assert accuracy.porosity_error(s, r) == pytest.approx(0.01)
    attrs = dict(config=full_config({"load.sigma0": 1e7, "grains.E": 1e10}), vstar=1e3, length=1.0, thickness_D=0.01)
    good = dict(vx_top=np.zeros(3), vy_top=np.zeros(3), h=np.ones(3), e_kin=np.zeros(3))
    assert stability.violations(attrs, good) == []
    assert stability.violations(attrs, dict(good, vx_top=np.array([0, np.nan, 0]))) == ["vx_top is not finite"]
    assert "wall speed" in stability.violations(attrs, dict(good, vx_top=np.array([0, 500.0, 0])))[0]


def test_swing_and_scaled_errors():
    t = np.linspace(0, 1, 101)
    ref = dict(t=t, t_forcing=t - 0.5, h=np.sin(2 * np.pi * t), P=np.cos(2 * np.pi * t))
    s = dict(ref, h=ref["h"] + 0.1 * t, P=ref["P"] + 0.3)
    assert accuracy.swing_error(s, ref, "h") == pytest.approx(0.1, rel=1e-3)   # forcing part only (t >= 0.5): swing 1
    assert accuracy.scaled_error(s, ref, "P", 0.6) == pytest.approx(0.5)


@pytest.mark.parametrize("preset", ["small", "paper"])
def test_the_accuracy_record_was_measured_on_todays_defaults_and_resolves_every_knob(preset):
    """results/accuracy/<preset>.json (make accuracy; the paper part run once): every case with the physics hash
    the current defaults give it, and each knob's error above the round-off floor of its scene (the scenes were
    chosen so that the reference is not swamped by chaos)."""
    from study.accuracy_cases import read_record, record_path, stale_rows
    rec = read_record(preset)
    if rec is None and preset == "paper":
        pytest.skip("%s not made yet (yade -n -x yade_scripts/accuracy_study.py preset=paper, ~1 CPU-h)" % record_path(preset))
    assert rec, "%s is missing: make accuracy" % record_path(preset)
    assert stale_rows(preset, rec) == [], "make accuracy PRESET=%s: the record is stale" % preset
    rows = rec["cases"]
    for name, r in rows.items():
        floor = rows.get(r["scene"] + "_replicate")
        if "h" in r and floor and name != r["scene"] + "_replicate" and r.get("reference") == floor["reference"]:
            assert r["h"] > 3 * floor["h"], name
