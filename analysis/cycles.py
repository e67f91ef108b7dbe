"""Splitting a series into whole forcing cycles: the one cycle splitter of analysis/.

cycle_masks(t, period, t_start, t_end) yields a boolean mask of the samples of each complete cycle
[t_start + k T, t_start + (k+1) T) that ends by t_end (default: the last sample).
"""
import numpy as np

__all__ = ["cycle_masks"]


def cycle_masks(t, period, t_start, t_end=None):
    """Masks of the samples of each complete forcing cycle from t_start [s] (period T [s])."""
    t = np.asarray(t)
    t_end = t[-1] if t_end is None else t_end
    n = int(np.floor((t_end - t_start) / period + 1e-9))
    for k in range(max(n, 0)):
        yield (t >= t_start + k * period) & (t < t_start + (k + 1) * period)
