"""The rows of a preset's study tables (study/sweeps.py): draws, ladders, ramps, run-throughs, the time-step check."""
import os


from tests.conftest import ROOT


def test_replicate_rows_give_every_packing_its_draws():
    """make_sweeps replicate_all: 5 packings x 3 draws at each replicate frequency, dry and wet (i), the main
    packing's draw 0 left to the protocol tables; without it, the other packings and the main one's replicates."""
    from study import sweeps as ms
    thr = {s: {"dry": 0.6, "wet": 0.6} for s in (2, 3, 4, 5, 6)}
    draws = lambda rows: {(r["description"].split("_s")[0], r["layer.seed"], r["start.replicate"],
                           r["forcing.frequency"]) for r in rows}
    every = ms.replicate_rows("small", thr, [2, 3, 4, 5, 6], 2, 0.02, every=True)
    got = draws(every)
    assert len(every) == len(got) == 14 * 2 * len(ms.REPLICATE_FREQS)
    assert ("dry", 2, 0, 1) not in got and ("wet_i", 6, 2, 1000) in got
    main_only = draws(ms.replicate_rows("small", thr, [2, 3, 4, 5, 6], 2, 0.02))
    assert {(s, k) for _, s, k, _ in main_only} == {(3, 0), (4, 0), (5, 0), (6, 0), (2, 1), (2, 2)}


def test_ladder_rows_load_each_packing_from_its_own_threshold_and_ramps_name_their_replicate():
    """make_sweeps ladder: dry rows at LADDER_FREQS in LADDER's order (a table's lines stay put as draws join),
    trough margin above each packing's own continuous-sliding threshold; ladder_ramps: one dry threshold
    ramp per (packing, replicate) of LADDER_RAMPS, replicate kept."""
    from study import sweeps as ms
    thr = {4: {"dry": 0.71, "wet": 0.66}, 5: {"dry": 0.7628, "wet": 0.70}}
    rows = ms.ladder_rows("small", thr, ((4, 0), (5, 0), (5, 1), (5, 2)), 0.02)
    assert [(r["layer.seed"], r["start.replicate"], r["forcing.frequency"]) for r in rows] == [
        (s, k, f) for s, k in ((4, 0), (5, 0), (5, 1), (5, 2)) for f in ms.LADDER_FREQS]   # in the given order
    assert rows[2]["forcing.mean_over_sigma0"] == rows[1]["forcing.mean_over_sigma0"]      # a draw: its packing's loads
    assert rows[2]["description"] != rows[1]["description"]
    for r in rows:
        trough = r["forcing.mean_over_sigma0"] - r["forcing.amplitude_over_sigma0"]
        assert abs(trough - (thr[r["layer.seed"]]["dry"] + 0.02)) < 1e-9 and r["config"].startswith("configs/dry_cyclic")
    ramps = ms.ladder_ramp_rows("small")
    assert {(r["layer.seed"], r["start.replicate"]) for r in ramps} == {
        (s, k) for s, reps in ms.LADDER_RAMPS.items() for k in reps}
    assert all(r["config"].startswith("configs/dry_threshold.toml") and r["start.replicate"] > 0 for r in ramps)


def test_ramp_rate_rows_are_the_threshold_ramps_slower_by_the_stated_factor():
    """make_sweeps ramprate: one dry threshold ramp per RAMP_RATE_PACKINGS, at the threshold config's rate over
    SLOWER, resolving to a run name of its own (not the threshold table's run of that packing)."""
    from store.naming import run_name
    from configs import load_params
    from study import sweeps as ms
    files = [os.path.join(ROOT, "configs", "dry_threshold.toml"), os.path.join(ROOT, ms.PREP)]
    base = load_params(files, {"preset": "small"})
    rows = ms.ramp_rate_rows("small")
    assert [r["layer.seed"] for r in rows] == list(ms.RAMP_RATE_PACKINGS)
    for r in rows:
        assert abs(r["forcing.rate_over_sigma0"] * ms.SLOWER - base.forcing.rate_over_sigma0) < 1e-12
        keys = {k: v for k, v in r.items() if "." in k}
        slow = load_params(files, dict(keys, preset="small"))
        fast = load_params(files, {"preset": "small", "layer.seed": r["layer.seed"]})
        assert run_name(slow) != run_name(fast)


def test_shakedown_rows_run_the_cut_draws_through_as_the_study_rows_they_repeat():
    """make_sweeps shakedown: the SHAKEDOWN_CUT rows come last (the table's earlier lines stay put), without
    the stop rule, through the study row's whole duration (or SHAKEDOWN_CYCLES at SHAKEDOWN_FREQS), and
    otherwise the keys of the wet (i) study row or replicate they repeat (the same draw)."""
    from study import sweeps as ms
    thr = {1: {"dry": 0.7184, "wet": 0.6686}, 2: {"dry": 0.7046, "wet": 0.7158}}
    rows = ms.shakedown_rows("paper", thr, [1, 2], 0.02)
    cut = rows[-len(ms.SHAKEDOWN_CUT):]
    _, p0 = ms.loads(thr[1], 0.02, ms.PAIRS["i"])
    for r, (f, k) in zip(cut, ms.SHAKEDOWN_CUT):
        study = ms.rows_for("paper", thr, "wet_cyclic.toml", 1, p0, ms.PAIRS["i"], (f,), "wet_i", replicate=k)[0]
        assert r["failure.stop_cycles"] == 0.0 and r["forcing.frequency"] == f and r["start.replicate"] == k
        want = ms.SHAKEDOWN_CYCLES if f in ms.SHAKEDOWN_FREQS else study["forcing.cycles"]
        assert r["forcing.cycles"] == want
        same = [key for key in study if "." in key and key not in ("forcing.cycles", "failure.stop_cycles")]
        assert all(r[key] == study[key] for key in same), [key for key in same if r[key] != study[key]]
    assert len({r["description"] for r in rows}) == len(rows)


def test_dt_check_rows_give_each_frequency_its_draws_at_every_step_the_study_does_not_use():
    """make_sweeps dtcheck: for each DT_CHECK_DRAWS frequency, replicates 0..n-1 at each DT_CHECK step other
    than the study's own for that frequency (issue 10: replicates at each step), at the study's dry loads."""
    from study import sweeps as ms
    thr = {1: {"dry": 0.7184, "wet": 0.6686}}
    rows = ms.dt_rows("paper", thr, 1, 0.02)
    for f, n in ms.DT_CHECK_DRAWS.items():
        mine = [r for r in rows if r["forcing.frequency"] == f]
        steps = {r["numerics.dt_over_tcrit"] for r in mine}
        assert len(steps) == len(ms.DT_CHECK) - 1 and steps < set(ms.DT_CHECK)   # the study's own step is its rows
        for dt in steps:
            assert sorted(r["start.replicate"] for r in mine if r["numerics.dt_over_tcrit"] == dt) == list(range(n))
    assert len({r["description"] for r in rows}) == len(rows)
    trough = thr[1]["dry"] + 0.02                                  # the margin above the sliding threshold
    assert all(abs(r["forcing.mean_over_sigma0"] - r["forcing.amplitude_over_sigma0"] - trough) < 1e-9 for r in rows)
