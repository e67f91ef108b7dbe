"""Failure cycle by cycle (analysis/cycle_slips.py) and the observation stop (physics.forcing.observation_end) on
synthetic runs with a known answer."""
import numpy as np
import pytest

from analysis import cycle_slips
from analysis.failure import windowed_slip_rate
from physics.forcing import observation_end

T, D, VSTAR, VTH = 1.0, 1.0, 1.0, 1e-4


def slipping_run():
    """6 cycles: a slip of 0.5 d over 0.1 T in cycles 1 and 3 (arrested), a slide from 5.5 T to the end."""
    t = np.arange(0.0, 6.0, 1e-3)
    x = 0.5 * np.clip((t - 1.2) / 0.1, 0, 1) + 0.5 * np.clip((t - 3.2) / 0.1, 0, 1) + 0.2 * np.clip(t - 5.5, 0, None)
    vx = np.gradient(x, t)
    phi = 0.18 + 0.001 * np.floor(t)        # a ratchet of 1e-3 a cycle, stepping at each cycle's start
    rate = np.nan_to_num(windowed_slip_rate(t, x, 0.05 * T))
    return t, x, vx, phi, rate


def test_each_cycle_reads_its_own_slip_peak_and_arrest():
    rows = cycle_slips.per_cycle(*slipping_run(), T, 0.0, VSTAR, VTH, D)
    assert [r["cycle"] for r in rows] == [0, 1, 2, 3, 4, 5] and rows[-1]["part"] is False
    assert [r["failed"] for r in rows] == [False, True, False, True, False, True]
    assert [r["arrested"] for r in rows] == [False, True, False, True, False, False]   # the last slide goes on
    assert rows[1]["slip_d"] == pytest.approx(0.5, abs=1e-3) and rows[5]["slip_d"] == pytest.approx(0.1, abs=1e-3)
    assert rows[1]["peak_rate"] == pytest.approx(5.0, rel=1e-2)        # 0.5 d in 0.1 T, windowed over 0.05 T
    assert rows[1]["peak_v"] == pytest.approx(5.0, rel=1e-2)
    assert rows[2]["dphi"] == pytest.approx(0.0, abs=1e-12)             # the ratchet's step lies at the cycle edge
    assert cycle_slips.cycles_after_first(rows) == 4


def test_no_failure_has_no_cycles_after_it_and_a_part_cycle_is_flagged():
    t = np.arange(0.0, 2.5, 1e-3)
    flat = np.zeros_like(t)
    rows = cycle_slips.per_cycle(t, flat, flat, flat + 0.18, flat, T, 0.0, VSTAR, VTH, D)
    assert [r["part"] for r in rows] == [False, False, True] and cycle_slips.cycles_after_first(rows) is None


def test_compact_groups_long_runs_keeping_their_extremes():
    rows = cycle_slips.per_cycle(*slipping_run(), T, 0.0, VSTAR, VTH, D)
    c = cycle_slips.compact(rows, max_rows=3)
    assert c["group"] == 2 and c["cycle"] == [0, 2, 4]
    assert c["failed"] == [True, True, True] and c["arrested"] == [True, True, False]
    assert c["slip_d"][0] == pytest.approx(0.5, abs=1e-3) and max(c["peak_rate"]) == pytest.approx(5.0, rel=1e-2)
    assert cycle_slips.compact(rows)["group"] == 1


@pytest.mark.parametrize("t_first, end", [(0.2, 4.0), (0.999, 4.0), (1.0, 5.0), (2.5, 6.0)])
def test_observation_ends_whole_cycles_after_the_slips_cycle(t_first, end):
    """3 cycles past the cycle of the first slip: a slip anywhere in cycle k stops the run at (k + 4) T."""
    assert observation_end(t_first, 0.0, T, 3) == pytest.approx(end)


def _table(peaks, mins, ends):
    n = len(peaks)
    return dict(cycle=list(range(n)), part=[False] * n, peak_rate=peaks, min_rate=mins, end_rate=ends,
                peak_v=peaks, slip_d=[0.0] * n, failed=[p > VTH for p in peaks], arrested=[False] * n, dphi=[0.0] * n)


@pytest.mark.parametrize("peaks, mins, ends, mode", [
    ([5e-4, 2e-4, 3e-4], [0, 0, 0], [0, 0, 0], "non-failure"),            # micro-slips under 1e-3 V*: no slide
    ([1e-2, 1e-6, 1e-6, 1e-6], [0, 0, 0, 0], [1e-6] * 4, "single slide"),   # a first-cycle slide that shakes down
    ([1e-2, 1e-2, 1e-2], [1e-6] * 3, [1e-6] * 3, "I"),                     # slides each cycle, each arrests
    ([3e-2, 4e-2, 4e-2], [1e-6, 2e-3, 2e-3], [3e-2, 3e-2, 3e-2], "II"),     # never arrests, rate swings 20x
    ([3e-2, 4e-2, 4e-2], [1e-6, 3e-2, 3.5e-2], [3e-2, 4e-2, 4e-2], "III"),  # never arrests, barely modulated
])
def test_the_magnitude_reading_tells_the_papers_modes_from_micro_slips(peaks, mins, ends, mode):
    got = cycle_slips.magnitude_reading(_table(peaks, mins, ends))
    assert got["mode"] == mode and got["slides"] == sum(p >= cycle_slips.SLIDE_RATE for p in peaks)
