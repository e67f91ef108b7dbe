"""Render every paper figure from the study's records and runs; say which runs each figure still lacks.

Usage: /usr/bin/python3 figures/make_all.py [preset=small]      (make figures PRESET=small)
Exit status 1 when a figure lacks runs still to be made (its stale PNG/PDF from an earlier call is removed); a
figure drawn without some of its runs says on itself which and why.
"""
import glob
import importlib
import os
import sys

from common import out_dir, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing  # noqa: E402

FIGURES = ("fig1_forcing", "fig2_delay", "fig3_modes", "fig4_vmax", "fig5_porosity", "fig6_phase_space",
           "fig7_momentum_time", "fig8_momentum_freq", "fig9_shear", "fig_thickness_collapse")


def main(preset):
    """Draw every figure; the number of figures that lack runs still to be made (one drawn without some of its
    runs, or with nothing to draw because its draws' starts slid at the mean load, says so and counts none)."""
    missing = 0
    for name in FIGURES:
        try:
            importlib.import_module(name).main(preset)
        except Missing as e:
            missing += not e.outcome
            for stale in glob.glob(os.path.join(out_dir(), "%s_%s.*" % (name, preset))):
                os.remove(stale)
            print("%s: not drawn, %s%s" % (name, e, "" if e.outcome else
                                           " (yade_scripts/sweep_status.py preset=%s: what to run)" % preset))
    return missing


if __name__ == "__main__":
    sys.exit(1 if script(main, "make_all.py") else 0)
