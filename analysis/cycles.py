"""Splitting a series into whole forcing cycles: the one cycle splitter of analysis/.

cycle_masks(t, period, t_start, t_end) yields a boolean mask of the samples of each complete cycle
[t_start + k T, t_start + (k+1) T) that ends by t_end (default: the last sample); harmonic fits a series'
forcing-frequency oscillation over those cycles, harmonic_ratio compares two series by it.
"""
import numpy as np

__all__ = ["cycle_masks", "harmonic", "harmonic_ratio"]


def cycle_masks(t, period, t_start, t_end=None):
    """Masks of the samples of each complete forcing cycle from t_start [s] (period T [s])."""
    t = np.asarray(t)
    t_end = t[-1] if t_end is None else t_end
    n = int(np.floor((t_end - t_start) / period + 1e-9))
    for k in range(max(n, 0)):
        yield (t >= t_start + k * period) & (t < t_start + (k + 1) * period)


def harmonic(t, y, period, t_start, min_samples=10):
    """(mean, complex amplitude A, whole cycles used) of y at the forcing frequency 1/period [Hz] over the
    whole cycles after t_start [s]: y(t) ~ mean + Re(A exp(2 pi i t / period)). (nan, nan, n) when there is
    no whole cycle or fewer than min_samples samples a cycle."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    n = int(np.floor((t[-1] - t_start) / period + 1e-9))
    m = (t >= t_start) & (t < t_start + n * period)
    if n < 1 or m.sum() < min_samples * n:
        return float("nan"), complex(np.nan, np.nan), n
    mean = float(np.trapz(y[m], t[m]) / (t[m][-1] - t[m][0]))
    amp = 2 * np.trapz((y[m] - mean) * np.exp(-2j * np.pi * t[m] / period), t[m]) / (t[m][-1] - t[m][0])
    return mean, complex(amp), n


def harmonic_ratio(t, y, x, period, t_start, min_samples=10):
    """(complex amplitude of y over that of x at the forcing frequency (harmonic), whole cycles used):
    modulus = y's swing over x's, argument = y's phase minus x's [rad] (negative: y lags)."""
    (_, ay, n), (_, ax, _) = (harmonic(t, v, period, t_start, min_samples) for v in (y, x))
    return ay / ax, n
