"""Failure cycle by cycle (docs/analysis.md, "Failure cycle by cycle"): in each forcing cycle of a cyclic run, how
fast the top wall slipped, how far, and whether it arrested before the next cycle, so that a slip of a few times
the 1e-4 V* criterion is told from the paper's Mode I slide (peaks near 1e-2 V*, failing and arresting with every
cycle: its Sec. 3.1, Fig. 3A), and the porosity each cycle adds (the ratchet, its Sec. 3.3).

``per_cycle`` returns, for each whole cycle k = 0, 1, ... after t_start (and the last part cycle, flagged):
- ``peak_rate``: max |net slip rate over the criterion's window W| / V* over the cycle (the recorder's measure);
- ``min_rate``, ``end_rate``: min |windowed rate| / V* over the cycle (how deep the cycle modulates a slide) and
  at its last sample;
- ``peak_v``: max |V_top| / V* (instantaneous; carries the wall's elastic oscillation too);
- ``slip_d``: net displacement of the top wall over the cycle / d (the elastic back-and-forth nets ~0);
- ``failed``: peak_rate above the criterion v_th; ``arrested``: failed, and the windowed rate is back under
  v_th by the cycle's end;
- ``dphi``: porosity at the cycle's end minus at its start.
The magnitude reading (``magnitude_reading``, the second reading of failure beside the 1e-4 V* criterion; its rule
in docs/analysis.md, "Failure cycle by cycle", stated before it was applied): a cycle **slides** when its peak
windowed rate reaches SLIDE_RATE = 1e-3 V*, ten times the criterion and a tenth of the paper's Mode I peaks; a run
is then, counting a slide that runs through a cycle's end into the next as one episode: Mode I when episodes recur
(>= 2), each arrested; sliding without arrest when the last episode has run >= 2 cycles and goes on at the end of the
observed cycles, Mode II when its rate falls below MODULATED of its peak within most of the cycles it slides all
through, else Mode III; a single slide when there is one episode; no slide, non-failure. Pure numpy.
"""
import numpy as np

from analysis.cycles import cycle_masks

__all__ = ["per_cycle", "cycles_after_first", "compact", "MAX_ROWS", "SLIDE_RATE", "MODULATED", "magnitude_reading"]

MAX_ROWS = 200     # per-cycle rows a summary keeps; a longer run keeps groups of whole cycles (``group``)
SLIDE_RATE = 1e-3  # V*: a cycle slides at this peak windowed rate: 10 x the criterion (config failure.velocity_over_vstar
#                    = 1e-4), a tenth of the paper's Mode I peaks V/V* ~ 1e-2 (its Sec. 3.1, Fig. 3A); the margin scan's
#                    cycles split there: micro-slips of 1e-4-1e-3 V* and < 1 d, slides of >= 1e-2 V* and >= 10 d
#                    (docs/analysis.md, "Failure cycle by cycle")
MODULATED = 0.5    # a slide that does not arrest is modulated by the cycle (Mode II) when its windowed rate falls
#                    below this fraction of the cycle's peak, else continuous (Mode III)


def per_cycle(t, x, vx, phi, rate, period, t_start, vstar, v_th, d):
    """[dict(cycle, part, peak_rate, peak_v, slip_d, failed, arrested, dphi)] over the cycles after t_start [s]
    (module docstring). t [s], x, vx: top-wall x [m] and velocity [m/s]; phi: porosity; rate: windowed net slip
    rate [m/s]; v_th: criterion / V*; d [m]."""
    t, x, vx, phi, rate = (np.asarray(a, float) for a in (t, x, vx, phi, rate))
    gap = 1.5 * float(np.median(np.diff(t))) if t.size > 1 else 0.0   # a cycle ending within a sample is whole
    masks = list(cycle_masks(t, period, t_start, t[-1] + gap))
    tail = t >= t_start + len(masks) * period                          # the last part cycle, if any
    out = []
    for k, m in enumerate(masks + ([tail] if tail.sum() >= 2 else [])):
        if m.sum() < 2:
            break
        part = k == len(masks)
        r = np.abs(rate[m]) / vstar
        failed = bool(r.max() > v_th)
        out.append(dict(cycle=k, part=bool(part), peak_rate=float(r.max()), min_rate=float(r.min()), end_rate=float(r[-1]),
                        peak_v=float(np.max(np.abs(vx[m])) / vstar),
                        slip_d=float((x[m][-1] - x[m][0]) / d), failed=failed,
                        arrested=bool(failed and r[-1] <= v_th), dphi=float(phi[m][-1] - phi[m][0])))
    return out


def cycles_after_first(rows):
    """Whole cycles observed after the cycle of the first failure (None if no cycle failed)."""
    first = next((r["cycle"] for r in rows if r["failed"]), None)
    if first is None:
        return None
    return sum(1 for r in rows if r["cycle"] > first and not r["part"])


def compact(rows, max_rows=MAX_ROWS):
    """The rows as columns for a summary ({field: list}, ``group``: cycles a row holds); beyond max_rows, rows
    of ``group`` whole cycles: the max of the peaks, the sum of slips and dphi, failed if any failed, arrested if
    the group's last failing cycle arrested."""
    fields = ("cycle", "part", "peak_rate", "min_rate", "end_rate", "peak_v", "slip_d", "failed", "arrested", "dphi")
    g = max(1, int(np.ceil(len(rows) / max_rows)))
    grouped = []
    for i in range(0, len(rows), g):
        chunk = rows[i:i + g]
        fails = [r for r in chunk if r["failed"]]
        grouped.append(dict(cycle=chunk[0]["cycle"], part=chunk[-1]["part"],
                            peak_rate=max(r["peak_rate"] for r in chunk), min_rate=min(r["min_rate"] for r in chunk),
                            end_rate=chunk[-1]["end_rate"],
                            peak_v=max(r["peak_v"] for r in chunk),
                            slip_d=sum(r["slip_d"] for r in chunk), failed=bool(fails),
                            arrested=bool(fails and fails[-1]["arrested"]), dphi=sum(r["dphi"] for r in chunk)))
    out = {f: [r[f] for r in grouped] for f in fields}
    out["group"] = g
    return out


def magnitude_reading(table, slide_rate=SLIDE_RATE):
    """The magnitude reading of a summary's per-cycle table (``compact``'s columns; module docstring): {mode
    ("non-failure", "single slide", "I", "II", "III"), slides (cycles that slide), episodes (slides counted once
    across the cycle ends they run through), cycles (whole cycles observed), first (the first sliding cycle, None),
    peak (max peak rate / V*)}. Rows that group several cycles count as one (a run longer than MAX_ROWS cycles)."""
    whole = [i for i, part in enumerate(table["part"]) if not part]
    peak, end, low = table["peak_rate"], table["end_rate"], table["min_rate"]
    episodes = []
    for i in whole:
        if peak[i] < slide_rate:
            continue
        if episodes and episodes[-1][-1] == i - 1 and end[i - 1] >= slide_rate:
            episodes[-1].append(i)           # the slide of the cycle before runs on through its end
        else:
            episodes.append([i])
    out = dict(slides=sum(len(e) for e in episodes), episodes=len(episodes), cycles=len(whole),
               first=table["cycle"][episodes[0][0]] if episodes else None,
               peak=max(peak) if peak else float("nan"))
    ongoing = bool(episodes) and episodes[-1][-1] == whole[-1] and end[whole[-1]] >= slide_rate
    if not episodes:
        out["mode"] = "non-failure"
    elif ongoing and len(episodes[-1]) >= 2:
        through = [i for i in episodes[-1] if low[i] >= slide_rate]        # cycles the slide goes all through
        deep = sum(low[i] < MODULATED * peak[i] for i in through)
        out["mode"] = "III" if through and deep * 2 < len(through) else "II"
    elif len(episodes) == 1:
        out["mode"] = "single slide"
    else:
        out["mode"] = "I"
    return out
