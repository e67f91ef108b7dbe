"""Stiff and extreme cases: each runs stably (analysis.stability finds nothing) or is refused up front."""
import pytest

from analysis.stability import violations
from configs import ConfigError
from store.runfile import read_run
from tests.conftest import run_tiny, tiny_params

SHORT = dict(forcing__frequency=100.0, forcing__cycles=3.0, forcing__ramp_t0=200.0)


@pytest.mark.parametrize("name,over", [
    ("k_low", dict(fluid__k_mean=1e-16, layer__walls="uniform", fluid__drag="consistent", fluid__coupling_interval=8)),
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
    (["wet_cyclic.toml"], dict(fluid__coupling_interval=100), "coupling"),      # 15 t0 > 5.1 t0
    (["wet_cyclic.toml"], dict(fluid__coupling_interval=50), "coupling"),       # 7.6 t0: measured unstable
    (["wet_cyclic.toml"], dict(fluid__beta=1e-11), "coupling"),                 # 1.5 t0 > 1.0 t0
    (["wet_cyclic.toml"], dict(fluid__k_mean=1e-16), "Darcy time"),             # the default walls, undrained
    (["wet_cyclic.toml"], dict(fluid__k_mean=1e-16, layer__walls="uniform"), "Darcy time"),   # nodal drag
    (["wet_cyclic.toml"], dict(fluid__k_mean=1e-16, layer__walls="uniform", fluid__drag="consistent"),
     "coupling"),                                                              # 1.52 t0 > 1.22 t0
    (["wet_cyclic.toml"], dict(fluid__beta=0.0, fluid__coupling_interval=2), "coupling"),
])
def test_unstable_or_meaningless_cases_are_refused(files, over, words):
    with pytest.raises(ConfigError, match=words):
        tiny_params(files, **over)


def _scan_allowed(row):
    from study.stability_cases import scan_params
    try:
        scan_params(row["walls"], row["drag"], row["k"], row["beta"], row["coupling"], physics_checks=True)
        return True
    except ConfigError:
        return False


def test_no_run_the_coupling_bound_allows_was_unstable():
    """results/stability/coupling_scan.json (yade_scripts/coupling_scan.py): every run the current limits
    (coupling bound, undrained-grain rule) allow ran without a mechanical blow-up, and the bound is not vacuous:
    in each group measured on both sides of its edge it allows at least a third of the largest stable interval."""
    from study.stability_cases import SCAN_RECORD, read_record, scan_params
    rec = read_record(SCAN_RECORD)
    assert rec, "%s is missing: yade -n -x yade_scripts/coupling_scan.py" % SCAN_RECORD
    allowed_unstable = [r for r in rec["rows"] if _scan_allowed(r) and r["outcome"] == "unstable"]
    assert allowed_unstable == []
    groups = {}
    for r in rec["rows"]:
        groups.setdefault((r["walls"], r["drag"], r["k"], r["beta"]), []).append(r)
    checked = 0
    for key, rows in groups.items():
        stable = [r["T_t0"] for r in rows if r["outcome"] != "unstable"]
        if stable and any(r["outcome"] == "unstable" for r in rows) and all(_scan_allowed(dict(r, coupling=1)) for r in rows[:1]):
            p = scan_params(*key, 1)
            assert p.max_coupling_time / p.t0 >= max(stable) / 3, key
            checked += 1
    assert checked >= 3


def test_the_stability_table_was_measured_on_todays_defaults():
    """results/stability/matrix.json (make stability) holds every case of study/stability_cases.py with the
    physics hash the current defaults give it: a changed default, a case added or dropped, fails here until the
    matrix is run again (docs/stability.md's table is generated from that record)."""
    from study.stability_cases import RECORD, read_record, stale_rows
    rec = read_record(RECORD)
    assert rec, "%s is missing: make stability" % RECORD
    assert stale_rows(rec) == [], "make stability: the matrix's record is stale"
