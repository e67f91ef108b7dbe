"""Stiff and extreme cases: each runs stably (analysis.stability finds nothing) or is refused up front."""
import pytest

from analysis.stability import violations
from configs import ConfigError
from catalog.runfile import read_run
from tests.conftest import run_tiny, tiny_params

SHORT = dict(forcing__frequency=100.0, forcing__cycles=3.0, forcing__ramp_t0=200.0)


@pytest.mark.parametrize("name,over", [
    ("k_low", dict(fluid__k_mean=1e-16)),
    ("k_high", dict(fluid__k_mean=1e-8)),
    ("beta_zero", dict(fluid__beta=0.0, fluid__coupling_interval=1)),
    ("beta_1e-12", dict(fluid__beta=1e-12, fluid__coupling_interval=2)),
    ("one_cell_row", dict(fluid__grid_spacing_over_d=16.0)),
    ("cn_coupling_25", dict(fluid__scheme="crank_nicolson", fluid__coupling_interval=25)),   # D dt/dx^2 = 1.9
])
def test_wet_extremes_stay_bounded(work_dir, tiny_packing, name, over):
    p, path = run_tiny(work_dir, ["wet_cyclic.toml"], "stab_" + name, **dict(SHORT, **over))
    attrs, s, _ = read_run(path)
    assert attrs["status"] == "complete"
    assert violations(attrs, s) == []
    if name == "one_cell_row":
        assert attrs["grid_ny"] == 2


def test_ten_times_stiffer_grains(work_dir):
    p, path = run_tiny(work_dir, ["dry_cyclic.toml"], "stab_stiff", grains__E=1e11, **SHORT)
    attrs, s, _ = read_run(path)
    assert violations(attrs, s) == [] and attrs["dt"] < 0.35 * tiny_params().dt   # dt ~ E^-1/2


@pytest.mark.parametrize("files,over,words", [
    (["dry_cyclic.toml"], dict(forcing__frequency=1e4), "DEM steps"),        # tiny: 10 kHz x 36 too fast
    (["dry_cyclic.toml"], dict(forcing__failure_threshold_over_sigma0=0.68), "threshold"),   # at threshold
    (["wet_cyclic.toml"], dict(fluid__scheme="explicit", fluid__k_mean=1e-8), "explicit"),
    (["wet_cyclic.toml"], dict(fluid__scheme="explicit", fluid__beta=0.0), "explicit"),
    ([], dict(numerics__dt_over_tcrit=0.6), "dt_over_tcrit"),
    (["wet_cyclic.toml"], dict(fluid__scheme="crank_nicolson", fluid__coupling_interval=50), "L-stable"),
    (["wet_cyclic.toml"], dict(fluid__scheme="crank_nicolson", fluid__beta=0.0), "L-stable"),
    (["wet_cyclic.toml"], dict(fluid__coupling_interval=100), "coupling"),      # 15 t0 > 12.7 t0
    (["wet_cyclic.toml"], dict(fluid__beta=1e-11), "coupling"),                 # 1.5 t0 > 1.27 t0
    (["wet_cyclic.toml"], dict(fluid__beta=0.0, fluid__coupling_interval=2), "coupling"),
])
def test_unstable_or_meaningless_cases_are_refused(files, over, words):
    with pytest.raises(ConfigError, match=words):
        tiny_params(files, **over)
