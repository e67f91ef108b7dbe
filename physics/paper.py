"""Numbers quoted from the paper (../shared/paper/cyclic_gouge_paper.tex), each with where it is stated.

Only what the code compares against or builds a study from; the scene's own physics comes from the
config (configs/base.toml, configs/presets.toml cite Table 1 for their values).
"""

__all__ = ["PHI0", "PAIRS", "FREQUENCIES", "NON_FAILURE_WINDOW_HZ", "SIGMA_FAIL_OVER_SIGMA0"]

PHI0 = 0.185                            # initial porosity of the layer, Table 1
PAIRS = {"i": 0.07, "ii": 0.05}         # Delta P / sigma0 (= Delta sigma_n / sigma0) of the two pairs, Sec. 2.2
FREQUENCIES = (0.5, 1, 5, 10, 30, 50, 100, 200, 500, 1000, 5000, 10000)   # Hz, Sec. 2.2
NON_FAILURE_WINDOW_HZ = (30, 200)       # "non-failure window" (~30-200 Hz): abstract, Sec. 3.1, Fig. 4
SIGMA_FAIL_OVER_SIGMA0 = (0.67, 0.70)   # quasi-static sigma'_n at failure, "tau = 0.2 sigma0 ~ 70 % of strength", Sec. 2.2
