"""The config rejects bad input with a message naming the key, before any simulation time is spent."""
import math
import time

import pytest

from configs import ConfigError, load_params
from configs.cli import read_table_row, resolve
from tests.conftest import ROOT, tiny_params


def test_paper_preset_matches_table1():
    p = load_params([], {"preset": "paper"})
    assert p.grains.E == 1e10 and p.grains.rho_s == 2640 and p.grains.mu_g == 0.5
    assert p.load.sigma0 == 1e7 and p.load.tau_over_sigma0 == 0.2
    assert p.layer.h_over_d == 48 and p.layer.l_over_h == 1
    # t0 = d sqrt(pi rho_s / 6E) evaluated for Table 1 (the table prints 3.63e-6 s, see docs/choices.md)
    assert p.t0 == pytest.approx(0.01 * math.sqrt(math.pi * 2640 / 6e10))
    assert p.kn == pytest.approx(1e8)          # E d
    assert math.sqrt(p.mass_mean / p.kn) == pytest.approx(p.t0)


def test_frequency_scaling_is_h_squared_where_on_and_the_small_preset_runs_frequencies_as_given():
    """The small preset is the thickness series' 16 d layer at its own frequencies (docs/choices.md); the
    base's scaling f (h_ref/h)^2 stays for the tiny test preset and the pinned comparisons."""
    small = load_params([ROOT + "/configs/dry_cyclic.toml"], {"preset": "small", "forcing.frequency": 10.0})
    assert small.f_sim == 10.0 and small.time_scale == 1.0
    h16 = load_params([ROOT + "/configs/dry_cyclic.toml"], {"preset": "h16", "forcing.frequency": 10.0})
    assert small.flat == h16.flat                   # the same physics: only the run names' preset differs
    tiny = load_params([ROOT + "/configs/dry_cyclic.toml"], {"preset": "tiny", "forcing.frequency": 10.0})
    assert tiny.f_sim == pytest.approx(10.0 * (48 / 8) ** 2)
    pinned = load_params([ROOT + "/configs/dry_cyclic.toml"], {"preset": "small", "forcing.frequency": 10.0,
                                                               "forcing.frequency_scaling": True})
    assert pinned.f_sim == pytest.approx(10.0 * (48 / 16) ** 2)


@pytest.mark.parametrize("preset", ["small", "paper"])
def test_every_study_frequency_records_enough_profiles_a_period(preset):
    """Figs. 7-8 want >= output.profiles_per_period profiles a period (issue 10), also where the period is
    only ~27 t0 (10 kHz at paper scale) and min_sample_t0 alone would give 2.7."""
    from physics.paper import FREQUENCIES
    for f in FREQUENCIES:
        p = load_params([ROOT + "/configs/dry_cyclic.toml"], {"preset": preset, "forcing.frequency": f,
                                                              "forcing.cycles": 2,
                                                              "numerics.dt_over_tcrit": 0.05 if f > 1000 else 0.15})
        per_period = p.period / (p.sample_steps * p.dt * p.profile_samples)
        assert per_period >= p.output.profiles_per_period == 20, f
        # and no denser than that: within one DEM step of the sparser of the two rules
        assert p.sample_steps * p.dt > min(p.output.min_sample_t0 * p.t0, p.period / p.output.profiles_per_period) - p.dt


@pytest.mark.parametrize("key,value,words", [
    ("grains.nonsense", 1.0, "unknown key 'grains.nonsense'"),
    ("grains.E", -1.0, "grains.E"),
    ("grains.E", "stiff", "grains.E"),
    ("layer.seed", 1.5, "layer.seed"),
    ("numerics.dt_over_tcrit", 0.9, "numerics.dt_over_tcrit"),
    ("fluid.scheme", "magic", "fluid.scheme"),
    ("preset", "huge", "preset"),
])
def test_bad_values_name_the_key(key, value, words):
    with pytest.raises(ConfigError, match=words.replace("(", r"\(")):
        load_params([], {key: value})


def test_amplitude_crossing_threshold_is_refused():
    with pytest.raises(ConfigError, match="forcing.amplitude_over_sigma0.*threshold"):
        tiny_params(["dry_cyclic.toml"], forcing__failure_threshold_over_sigma0=0.70)
    with pytest.raises(ConfigError, match="forcing.amplitude_over_sigma0.*threshold"):
        tiny_params(["wet_cyclic.toml"], forcing__failure_threshold_over_sigma0=0.70)
    tiny_params(["dry_cyclic.toml"], forcing__failure_threshold_over_sigma0=0.60)   # 0.68 > 0.60: fine


def test_under_resolved_period_is_refused():
    with pytest.raises(ConfigError, match="forcing.frequency.*DEM steps"):
        tiny_params(["dry_cyclic.toml"], forcing__frequency=2e5)


def test_explicit_scheme_outside_its_limit_is_refused():
    with pytest.raises(ConfigError, match="explicit"):
        tiny_params(["wet_cyclic.toml"], fluid__scheme="explicit", fluid__coupling_interval=100)


def test_batch_row_and_command_line(tmp_path):
    table = tmp_path / "sweep.table"
    table.write_text("# comment\nconfig preset forcing.frequency description\n"
                     "configs/dry_cyclic.toml tiny 5 d5\nconfigs/wet_cyclic.toml tiny 50 w50\n")
    assert read_table_row(str(table), 4)["forcing.frequency"] == "50"
    p, flags = resolve(["forcing.cycles=2"], ROOT, environ={"YADE_BATCH": "%s:4" % table})
    assert p.forcing.kind == "cyclic_pressure" and p.forcing.frequency == 50 and p.forcing.cycles == 2
    p, flags = resolve(["configs/dry_cyclic.toml", "preset=tiny", "interactive=1"], ROOT, environ={})
    assert flags == {"interactive": 1, "pause_at": None} and p.forcing.kind == "cyclic_sigma"
    # a pause deadline: the earliest of pause_at, pause_after and $GOUGE_PAUSE_AT; a bad or past one is refused
    soon = time.time() + 600
    _, flags = resolve(["configs/dry_cyclic.toml", "preset=tiny", "pause_after=60"], ROOT,
                       environ={"GOUGE_PAUSE_AT": "%.0f" % soon})
    assert abs(flags["pause_at"] - (time.time() + 60)) < 5
    _, flags = resolve(["configs/dry_cyclic.toml", "preset=tiny"], ROOT, environ={"GOUGE_PAUSE_AT": "%.0f" % soon})
    assert flags["pause_at"] == round(soon)
    for argv, env, key in ((["pause_after=-1"], {}, "pause_after"), (["pause_at=9am"], {}, "pause_at"),
                           ([], {"GOUGE_PAUSE_AT": "%.0f" % (time.time() - 1)}, "GOUGE_PAUSE_AT")):
        with pytest.raises(ConfigError, match=key):
            resolve(["configs/dry_cyclic.toml", "preset=tiny"] + argv, ROOT, environ=env)


def test_unknown_preparation_or_wall_kind_is_refused_naming_the_key():
    from configs.params import ConfigError
    from tests.conftest import tiny_params
    for key, bad in (("prep__kind", "shaken"), ("layer__walls", "smooth"), ("layer__top_wall_mass", "heavy"),
                     ("grains__restitution_match", "both"), ("start__kind", "later")):
        with pytest.raises(ConfigError, match=key.replace("__", ".")):
            tiny_params(**{key: bad})


def test_interactive_flag_is_validated_and_writes_aside():
    from configs.params import ConfigError
    with pytest.raises(ConfigError, match="interactive"):
        resolve(["configs/dry_cyclic.toml", "preset=tiny", "interactive=yes"], ROOT, environ={})
    p, flags = resolve(["configs/dry_cyclic.toml", "preset=tiny", "interactive=1"], ROOT, environ={})
    assert p.output.dir.endswith("interactive") and p.output.overwrite


def test_grid_finer_than_a_grain_is_refused():
    from configs.params import ConfigError
    from tests.conftest import tiny_params
    with pytest.raises(ConfigError, match="fluid.grid_spacing_over_d"):
        tiny_params(["wet_cyclic.toml"], fluid__grid_spacing_over_d=0.5)


def test_every_numeric_and_choice_key_of_base_has_a_range():
    """A key added to base.toml without a range would accept any value: every number and every choice
    (string keys other than paths and names) must be range-checked."""
    from configs.params import BASE, RANGES, _read_toml
    flat = _read_toml(BASE)
    free = ("output.dir", "output.name", "output.packing_dir")
    missing = [k for k, v in flat.items() if not isinstance(v, bool) and k not in RANGES and k not in free]
    assert missing == []
    assert [k for k in RANGES if k not in flat] == []               # and no range for a key that is gone


def test_range_helpers_say_what_they_check():
    from configs.params import in_range, one_of, positive
    pred, text = in_range(0, 1, closed_lo=False, closed_hi=True)
    assert (pred(0), pred(1e-12), pred(1), pred(1.0001)) == (False, True, True, False) and text == "in (0, 1]"
    pred, text = in_range(0.1, 0.5)
    assert (pred(0.1), pred(0.5)) == (True, False) and text == "in [0.1, 0.5)"
    assert positive("Pa")[1] == "> 0 Pa" and not positive()[0](0)
    assert one_of(("a", "b"))[0]("b") and one_of(("a", "b"))[1] == "one of ('a', 'b')"


def test_driver_options_are_declared_validated_and_named_in_one_line():
    from bootstrap import PRESET, Option, OptionError, integers, parse_options
    opts = (PRESET, Option("packings", integers, [1, 2, 3], "seeds"), Option("margin", float, 0.02, "sigma0"))
    o = parse_options(["packings=4,5", "preset=paper"], opts, "x.py")
    assert (o.preset, o.packings, o.margin) == ("paper", [4, 5], 0.02)
    for argv, said in ((["margin=big"], "x.py: margin = 'big'"), (["preset=huge"], "unknown preset"),
                       (["packing=1"], "unknown argument 'packing=1'"), (["a.table"], "unknown argument 'a.table'")):
        with pytest.raises(OptionError, match=said):
            parse_options(argv, opts, "x.py")
    o = parse_options(["configs/x.toml", "grains.d=0.02", "t.table", "preset=small"], opts, "x.py", tables=True,
                      passthrough=True)
    assert o.rest == ["configs/x.toml", "grains.d=0.02"] and o.tables[0].endswith("t.table")
    rep = parse_options(["preset=paper", "preset=small"], (Option("preset", str, None, "", repeat=True),), "s.py")
    assert rep.preset == ["paper", "small"]


def test_cyclic_samples_resolve_the_failure_window_without_adding_profiles():
    """configs/params.py sample_dt: at the paper's 0.5-5 Hz the period's 100 samples are 540-5400 t0
    apart, longer than the criterion's W = 1000 t0, so the cap samples at 0.3 W (docs/analysis.md: the
    windowed max within 7 %); above ~10 Hz nothing changes; the profiles stay ~20 a period either way."""
    def params(f, cap):
        return load_params([ROOT + "/configs/" + n for n in ("dry_cyclic.toml", "prep/granfrix.toml")],
                           {"preset": "paper", "forcing.frequency": f, "output.max_sample_over_window": cap})
    for f in (0.5, 1.0, 5.0):
        p, legacy = params(f, 0.3), params(f, 0.0)
        assert p.sample_steps * p.dt <= 0.3 * p.slip_window < legacy.sample_steps * legacy.dt
        assert p.slip_window == pytest.approx(1000 * p.t0)
    for f in (30.0, 1000.0):
        assert params(f, 0.3).sample_steps == params(f, 0.0).sample_steps
    for f in (0.5, 1.0, 5.0, 30.0, 1000.0):
        p = params(f, 0.3)
        per_period = p.period / (p.sample_steps * p.dt) / p.profile_samples
        assert 20 <= per_period <= 25


def test_a_clock_time_means_its_next_occurrence():
    """bootstrap.clock: an HH:MM already passed today is the same time tomorrow (a session crossing
    midnight names its end), one still ahead is today's; an epoch time in the past is refused."""
    import time
    from bootstrap import clock
    earlier = time.localtime(time.time() - 120)
    ahead = clock("%02d:%02d" % (earlier.tm_hour, earlier.tm_min)) - time.time()
    soon = clock("%02d:%02d" % time.localtime(time.time() + 180)[3:5]) - time.time()
    assert 23 * 3600 < ahead < 24 * 3600 and 0 < soon < 240
    with pytest.raises(ValueError, match="lies in the past"):
        clock("1000")
