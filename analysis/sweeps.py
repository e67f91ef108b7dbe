"""The study's rules for a cyclic row, shared by every table that runs them (yade_scripts/make_sweeps.py, the
clock study's analysis/clock_tables.py): how long a run lasts and which DEM step it takes at a frequency.

Durations (docs/choices.md, "durations"): 4 cycles up to 10 Hz (the stop rule ends a failing run 2 cycles after
its onset), 10 cycles at 30-200 Hz, and ``HIGH_F_T0`` = 1e5 t0 from 500 Hz (Mode III appears "after many
cycles", paper Fig. 3D). Rows whose period would be under ``STEPS_PER_PERIOD`` DEM steps get a smaller
numerics.dt_over_tcrit; rows up to ``LOW_F_HZ`` run at ``LOW_F_DT`` = 0.3 t_crit (docs/choices.md, "time
step": the dt check found its outcome statistics those of 0.075 t_crit).
"""
import os

from configs import load_params

__all__ = ["HIGH_F_T0", "STEPS_PER_PERIOD", "LOW_F_HZ", "LOW_F_DT", "duration_keys"]

HIGH_F_T0 = 1.0e5                        # t0 of the runs from 500 Hz
STEPS_PER_PERIOD = 60                    # > the refused 50 (configs/params.py MIN_STEPS_PER_PERIOD)
LOW_F_HZ, LOW_F_DT = 10, 0.3             # rows up to 10 Hz run at 0.3 t_crit (docs/choices.md, "time step")


def duration_keys(preset, f, proto, extra, root, prep):
    """forcing.cycles, forcing.frequency and numerics.dt_over_tcrit of a row at frequency f [Hz] of preset
    (protocol file ``proto`` under configs/, preparation file ``prep``), validated with ``extra`` keys now."""
    p = load_params([], {"preset": preset})
    keys = {"forcing.frequency": f}
    if f <= 10:
        keys["forcing.cycles"] = 4.0
    elif f <= 200:
        keys["forcing.cycles"] = 10.0
    else:
        keys["forcing.cycles"] = round(HIGH_F_T0 * p.t0 * f * p.time_scale, 1)
    steps = 1.0 / (f * p.time_scale) / p.dt
    keys["numerics.dt_over_tcrit"] = LOW_F_DT if f <= LOW_F_HZ else p.numerics.dt_over_tcrit
    if steps < STEPS_PER_PERIOD:
        keys["numerics.dt_over_tcrit"] = round(p.numerics.dt_over_tcrit * steps / STEPS_PER_PERIOD, 4)
    load_params([os.path.join(root, "configs", proto), os.path.join(root, prep)], dict(keys, preset=preset, **extra))
    return keys
