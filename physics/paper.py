"""Numbers quoted from the paper, each with where it is stated: P. Sarma, E. Aharonov, R. Toussaint, S. Parez,
*How effective normal stress oscillations advance failure in fault gouge: frequency dependence, non-failure
window, and the role of dilation* (data: https://doi.org/10.5281/zenodo.21031756).

Only what the code compares against or builds a study from; the scene's own physics comes from the
config (configs/base.toml, configs/presets.toml cite Table 1 for their values).
"""

__all__ = ["PHI0", "PAIRS", "LAMBDA_T0", "FREQUENCIES", "NON_FAILURE_WINDOW_HZ", "SIGMA_FAIL_OVER_SIGMA0", "MODE_BANDS_HZ",
           "MODE_I_PEAK", "PHI_F", "paper_mode"]

PHI0 = 0.185                            # initial porosity of the layer, Table 1
PAIRS = {"i": 0.07, "ii": 0.05}         # Delta P / sigma0 (= Delta sigma_n / sigma0) of the two pairs, Sec. 2.2
FREQUENCIES = (0.5, 1, 5, 10, 30, 50, 100, 200, 500, 1000, 5000, 10000)   # Hz, Sec. 2.2
LAMBDA_T0 = 232.5                        # velocity-strengthening coefficient lambda [t0], Table 1 ("wet")
NON_FAILURE_WINDOW_HZ = (30, 200)       # "non-failure window" (~30-200 Hz): abstract, Sec. 3.1, Fig. 4
MODE_I_PEAK = 1e-2                      # V/V* of Mode I's slides, "peak velocities V/V* ~ 1e-2", Sec. 3.1, Fig. 3A
PHI_F = (0.188, 0.189)                  # the failure porosity of the 1 Hz, 1 kHz and injection runs, Fig. 5
SIGMA_FAIL_OVER_SIGMA0 = (0.67, 0.70)   # quasi-static sigma'_n at failure, "tau = 0.2 sigma0 ~ 70 % of strength", Sec. 2.2

# the paper's regime map, Sec. 3.1 (its bold headings): (mode, lowest Hz, highest Hz) of its study frequencies;
# "Mode I ... (f ~ 0.5-1 Hz)", "Mode II ... (f ~ 5-10 Hz)", "Non-failure window ... (f ~ 30-200 Hz)",
# "Mode III ... (f >= 500 Hz)"; the same for both protocols and both pairs ("Both protocols produce the same
# response", conclusion 5)
MODE_BANDS_HZ = (("I", 0.5, 1.0), ("II", 5.0, 10.0), ("non-failure", 30.0, 200.0), ("III", 500.0, float("inf")))


def paper_mode(frequency_hz):
    """The paper's mode of a sheared layer at a frequency [Hz] (MODE_BANDS_HZ), None between its bands (e.g.
    20 Hz). Its tau = 0 runs (Sec. 4.2, Fig. 9) compare dilation only: no mode is stated for them."""
    return next((m for m, lo, hi in MODE_BANDS_HZ if lo <= frequency_hz <= hi), None)
