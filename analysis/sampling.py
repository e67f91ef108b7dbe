"""How far the failure criterion's max net slip rate falls when a run's samples are thinned (docs/analysis.md,
"Slip rate"; the measurement behind ``output.max_sample_over_window``). Pure."""
import numpy as np

from analysis.failure import windowed_slip_rate
from configs import params_of


INTERVALS_T0 = (50, 100, 150, 250, 270, 400, 540, 1000, 2690, 5380)   # t0: 0.3 W, the study's 10/5/1/0.5 Hz ones


MAX_OFFSETS = 12                                                       # sub-grid offsets tried per interval


def thinned_max_rates(t, x, window, step):
    """[max |(x(t) - x(t - window))/window|] over the sub-grids t[off::step], for up to MAX_OFFSETS offsets."""
    out = []
    for off in range(0, step, max(1, step // MAX_OFFSETS)):
        r = windowed_slip_rate(t[off::step], x[off::step], window)
        out.append(float(np.nanmax(np.abs(r))) if np.isfinite(r).any() else np.nan)
    return out


def resolution_lines(attrs, s, until=None):
    """Markdown lines of the measurement on one run file's (attrs, series)."""
    t, x = np.asarray(s["t"]), np.asarray(s["x_top"])
    if until:
        keep = t <= until
        t, x = t[keep], x[keep]
    t0, vstar = attrs["t0"], attrs["vstar"]
    window = min(params_of(attrs).failure.window_t0 * t0, attrs["period"])
    dt_sample = float(np.median(np.diff(t)))
    full = thinned_max_rates(t, x, window, 1)[0]
    out = ["%s: %d samples every %.1f t0 to t = %.4g s; W = %.0f t0; max |rate| / V* over W = %.3g"
           % (attrs.get("run_name", "run"), len(t), dt_sample / t0, t[-1], window / t0, full / vstar),
           "", "| samples every [t0] | / W | max rate / V*: min | median | max | of the full series' |",
           "|---|---|---|---|---|---|"]
    for interval in INTERVALS_T0:
        step = int(round(interval * t0 / dt_sample))
        if step < 1 or step * dt_sample > 0.5 * (t[-1] - t[0]):
            continue
        v = np.array(thinned_max_rates(t, x, window, step)) / vstar
        out.append("| %.0f | %.2f | %.3g | %.3g | %.3g | %.0f-%.0f %% |" % (
            step * dt_sample / t0, step * dt_sample / window, np.nanmin(v), np.nanmedian(v), np.nanmax(v),
            100 * np.nanmin(v) * vstar / full, 100 * np.nanmax(v) * vstar / full))
    return out
