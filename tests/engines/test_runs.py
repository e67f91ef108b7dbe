"""Short real runs: complete run files, the imposed sinusoid, the engines each scene has, Terzaghi."""
import numpy as np
import pytest

from store.runfile import machine, read_run
from tests.conftest import run_tiny


def labels(attrs):
    return [e.split(":")[-1] for e in attrs["engines"]]


def test_dry_cyclic_run_file_is_complete_and_follows_the_sinusoid(work_dir, tiny_packing):
    p, path = run_tiny(work_dir, ["dry_cyclic.toml"], "dry_cycle", forcing__cycles=1.0)
    attrs, s, prof = read_run(path)
    assert attrs["status"] == "complete"
    for key in ("config", "yade_version", "git_commit", "seed", "t0", "vstar", "phi0"):
        assert key in attrs
    # the CPU it stepped on (store.runfile.machine: a wet start is CPU-specific, docs/choices.md)
    assert attrs["machine"] == machine() and attrs["machine"]["cpu"] != "unknown"
    assert attrs["config"]["forcing.kind"] == "cyclic_sigma"
    need = {"t", "x_top", "y_top", "vx_top", "vy_top", "h", "phi", "sigma_n", "tau", "reaction_n",
            "reaction_t", "n_contacts", "e_kin"}
    assert need <= set(s)
    assert s["t"][-1] >= p.ramp_time + p.duration - p.sample_dt
    on = s["t_forcing"] >= 0
    sigma = p.load.sigma0 * (0.75 + 0.07 * np.sin(2 * np.pi * p.f_sim * s["t_forcing"][on]))
    # applied load read back from YADE's engine vs Eq. 9 (table interpolation error 3e-4 of the amplitude)
    assert np.max(np.abs(s["sigma_n"][on] - sigma)) < 1e-3 * 0.07 * p.load.sigma0
    assert np.all(s["tau"] == pytest.approx(0.2 * p.load.sigma0))
    assert {"y_centre", "solid_fraction", "vx", "vy", "density", "sigma_yy"} <= set(prof)
    # Love-Weber stress averaged over the layer = the wall's reaction (quasi-static at 1 Hz)
    r_at_prof = np.interp(prof["t"], s["t"], s["reaction_n"])
    late = prof["t"] > p.ramp_time
    assert np.allclose(prof["sigma_yy"][late].mean(axis=1), r_at_prof[late], rtol=0.1)
    # the dry scene has no fluid engine, grid or pressure fields
    assert "pore_fluid" not in labels(attrs) and "P_mean" not in s and "P_grid" not in prof
    assert "shear_load" in labels(attrs)


def test_tau_zero_scene_has_no_shear_load(work_dir, tiny_packing):
    p, path = run_tiny(work_dir, ["dry_cyclic.toml"], "dry_tau0", forcing__cycles=0.25,
                       load__tau_over_sigma0=0.0)
    attrs, s, _ = read_run(path)
    assert "shear_load" not in labels(attrs)
    assert np.all(s["tau"] == 0)


def test_a_velocity_driven_wall_moves_at_its_imposed_velocity_steps_once_and_keeps_sigma_n(work_dir, tiny_packing):
    """The velocity kind (physics.forcing.wall_velocity): the top wall's x advances at exactly V, then at the
    stepped V; its y stays free under the imposed sigma_n (the wall's mean reaction carries it); no shear load."""
    p, path = run_tiny(work_dir, ["dry_velocity.toml"], "dry_velocity", forcing__velocity_over_vstar=1e-2,
                       forcing__velocity_step_t0=800.0, forcing__velocity_after_over_vstar=2e-2,
                       forcing__duration=0.008)
    attrs, s, prof = read_run(path)
    assert attrs["status"] == "complete" and "shear_load" not in labels(attrs) and "drive" in labels(attrs)
    v = np.gradient(s["x_top"], s["t"]) / p.vstar
    t_step = p.ramp_time + 800.0 * p.t0
    before = (s["t"] > 0.1 * t_step) & (s["t"] < t_step - 20 * p.t0)
    after = s["t"] > t_step + 20 * p.t0
    assert np.allclose(v[before], 1e-2, rtol=1e-6) and np.allclose(v[after], 2e-2, rtol=1e-6)
    held = s["t"] > p.ramp_time
    assert np.allclose(s["sigma_n"][held], 0.75 * p.load.sigma0, rtol=1e-9)
    assert np.mean(s["reaction_n"][held]) == pytest.approx(0.75 * p.load.sigma0, rel=0.05)
    assert np.mean(s["reaction_t"][held]) > 0          # the layer resists the wall's motion
    assert "vx" in prof


def test_static_saturated_layer_obeys_terzaghi(work_dir, tiny_packing):
    """Uniform P0 at the base, at steady state: the grains' stress on the top wall is sigma_n - P0."""
    p, path = run_tiny(work_dir, ["wet_cyclic.toml"], "terzaghi", forcing__amplitude_over_sigma0=0.0,
                       forcing__mean_over_sigma0=0.25, forcing__ramp_t0=1000.0, forcing__duration=0.004)
    attrs, s, prof = read_run(path)
    assert "pore_fluid" in labels(attrs)
    late = s["t"] > s["t"][-1] * 0.6
    s0 = p.load.sigma0
    # Terzaghi at the wall: grains carry sigma_n - P_top (the wall feels the pore pressure under it)
    assert np.mean(s["reaction_n"][late] + s["P_top"][late]) == pytest.approx(s0, rel=0.02)
    assert np.mean(s["P_top"][late]) == pytest.approx(0.25 * s0, rel=0.1)   # near P0: diffusion + dilatancy
    assert prof["P_grid"].shape[1:] == (attrs["grid_ny"], attrs["grid_nx"])
    # Carman-Kozeny (Eq. 7) is calibrated on the grid's own porosity at the start: the porosity it names is the
    # volume mean of the first recorded grid (equal control volumes inside, half-cells on the wall rows)
    from physics.pore_fluid_ref import carman_kozeny
    g = np.asarray(prof["phi_grid"][0], float)
    w = np.ones_like(g)
    w[0, :] = w[-1, :] = 0.5
    assert abs(float(np.sum(g * w) / np.sum(w)) - attrs["phi0_grid"]) < 5e-3
    # the analysis reads the run's own k_c: its permeability at the run's grid porosity is the run's k_mean,
    # where a k_c calibrated again on the layer's phi0 (which the grid's differs from) would not be
    from analysis.pressure_lag import run_k_c
    from physics.pore_fluid_ref import calibrated_k_c
    n = p.fluid.carman_kozeny_exponent
    assert carman_kozeny(attrs["phi0_grid"], run_k_c(attrs), n) == pytest.approx(p.fluid.k_mean, rel=1e-12)
    assert attrs["phi0_grid"] == attrs["phi0"] or calibrated_k_c(p.fluid.k_mean, attrs["phi0"], n) != run_k_c(attrs)
    # the alternating walls' 2x grains over-fill some wall-row nodes of the 2 d grid: those are floored at
    # the densest disk packing, so the grid holds a little less solid than the layer (docs/stability.md)
    assert attrs["phi0"] - 1e-9 <= attrs["phi0_grid"] < attrs["phi0"] + 0.03
    assert np.min(prof["phi_grid"]) >= p.fluid.phi_clip_min - 1e-12


def test_dry_and_wet_agree_in_the_first_cycle(work_dir, tiny_packing):
    """Same packing, same effective-stress forcing (sin for dry, cos for wet: compare sigma'_n in phase)."""
    common = dict(forcing__cycles=1.0, forcing__frequency=1.0)
    # loads well above the tiny layer's threshold (~0.73 sigma0): a failing layer's reaction is dynamic
    pd, dry = run_tiny(work_dir, ["dry_cyclic.toml"], "eq_dry", forcing__mean_over_sigma0=0.85, **common)
    pw, wet = run_tiny(work_dir, ["wet_cyclic.toml"], "eq_wet", forcing__mean_over_sigma0=0.15, **common)
    _, sd, _ = read_run(dry)
    _, sw, _ = read_run(wet)
    # dry follows sin, wet cos: each is compared with its own target sigma'_n(t), then their porosity
    # excursions over the cycle with each other (zeta_P << T: the fluid adds only a small delay)
    s0 = pd.load.sigma0
    for s in (sd, sw):
        on = s["t_forcing"] > 0
        assert np.max(np.abs(s["reaction_n"][on] - s["sigma_eff_target"][on])) < 0.05 * s0
    dphi_d = np.ptp(sd["phi"][sd["t_forcing"] > 0])
    dphi_w = np.ptp(sw["phi"][sw["t_forcing"] > 0])
    assert 0.5 < dphi_w / dphi_d < 2.0


def test_grid_porosity_is_the_layer_porosity_with_uniform_walls(work_dir):
    """Solid conservation of the grain -> grid spreading: with walls no grain of which reaches past its
    boundary half-cell and no porosity floor, the grid's mean porosity is the layer's exactly; the floor
    (the densest disk packing) moves it by less than 1e-3."""
    import os
    over = dict(output__packing_dir=os.path.join(work_dir, "packings_uniform"), forcing__cycles=0.25,
                forcing__frequency=10.0, fluid__phi_clip_min=0.0)
    p, path = run_tiny(work_dir, ["wet_cyclic.toml", "prep/uniform_walls.toml"], "uniform_grid", **over)
    attrs, s, prof = read_run(path)
    assert attrs["phi0_grid"] == pytest.approx(attrs["phi0"], abs=1e-9)
    over.pop("fluid__phi_clip_min")
    _, path = run_tiny(work_dir, ["wet_cyclic.toml", "prep/uniform_walls.toml"], "uniform_grid_floor", **over)
    assert read_run(path)[0]["phi0_grid"] == pytest.approx(attrs["phi0"], abs=1e-3)


def test_loss_probe_takes_the_dashpot_and_sliding_off_every_contact_new_ones_too(work_dir, tiny_packing):
    """yade_scripts/loss_probe.py with dashpot=0 sliding=0: every contact at the run's end (those made
    during the run included) has cn = 0 and a friction cap of NO_SLIDING_MU, while the config (and so the
    run's name hash and its start) is the study's; the run file lies under <output.dir>/probes."""
    import os
    import subprocess
    from tests.conftest import ROOT
    out_dir = os.path.join(work_dir, "probe_runs")
    cmd = ["yade", "-n", "-x", os.path.join(ROOT, "yade_scripts", "loss_probe.py"), "configs/dry_cyclic.toml",
           "preset=tiny", "forcing.frequency=500", "forcing.cycles=2", "output.dir=" + out_dir,
           "output.packing_dir=" + os.path.join(work_dir, "packings"), "windows=0,1,2", "dashpot=0", "sliding=0"]
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert res.returncode == 0, res.stdout + res.stderr
    assert "| probe | cycles |" in res.stdout
    (name,) = [n for n in os.listdir(os.path.join(out_dir, "probes")) if n.endswith(".h5")]
    assert name.endswith("_dashpot0_sliding0.h5")
    attrs = read_run(os.path.join(out_dir, "probes", name))[0]
    assert attrs["probe_contacts"] > 0 and attrs["probe_max_cn"] == 0.0 and attrs["probe_min_friction"] >= 1e3
    assert 0.0 < attrs["probe_max_ft_over_fn"] < attrs["probe_min_friction"]     # no contact reached its cap
    assert attrs["config"]["grains.mu_g"] == 0.5 and attrs["config"]["grains.restitution"] > 0
    assert not [n for n in os.listdir(out_dir) if n.endswith(".h5")]


def test_a_run_sampled_sparser_than_its_config_asks_is_superseded_and_a_resume_keeps_its_own_sampling(
        work_dir, tiny_packing):
    """store.status.undersampled / engines.runner: a complete run file made before the failure window's
    sampling cap (output.max_sample_over_window = 0, 4 samples a period: T/4 = 1870 t0 > 0.3 W) is moved to
    superseded/ when its row is run with the cap, which samples at 0.3 W; a config asking sparser samples
    than an existing run file resumes it with the file's own sampling keys."""
    import os
    from store.status import file_undersampled
    from engines import runner
    from tests.conftest import tiny_params
    over = dict(forcing__frequency=1.0, forcing__cycles=0.2, output__samples_per_period=4, output__profiles_per_period=0)
    p0, path = run_tiny(work_dir, ["dry_cyclic.toml"], "sparse", output__max_sample_over_window=0.0,
                        output__overwrite=False, **over)
    a0, _, _ = read_run(path)
    p1 = tiny_params(["dry_cyclic.toml"], output__packing_dir=p0.output.packing_dir, output__dir=p0.output.dir,
                     output__name="sparse", **over)
    assert a0["sample_dt"] > 0.3 * p1.slip_window * 1.5 and file_undersampled(path, p1)
    runner.run(p1, log=lambda *a: None)
    a1, _, _ = read_run(path)
    moved = os.path.join(os.path.dirname(path), "superseded", "sparse.1.h5")
    assert read_run(moved)[0]["sample_dt"] == a0["sample_dt"]              # nothing written is lost
    assert a1["sample_dt"] <= 0.3 * p1.slip_window and not file_undersampled(path, p1)
    kept = runner._with_own_sampling(p0, path)                              # p0 asks sparser: the file's keys
    assert kept.sample_steps * kept.dt == pytest.approx(a1["sample_dt"]) and p0.sample_steps != kept.sample_steps
