"""Every driver's first import: the repository root, and one command-line convention for all drivers.

A driver (yade_scripts/, figures/, benchmarks/) begins with the one line that makes the repository
importable under ``yade -x`` (which puts neither the script's folder nor the repository on sys.path) and
under ``/usr/bin/python3``, then takes its options from here::

    import os, sys; sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))
    from bootstrap import ROOT, Option, driver_options   # noqa: E402

Command lines are ``key=value`` words, like config keys (configs/options.py, re-exported here).
"""
from configs import ROOT  # noqa: F401  (the repository root, configs/__init__.py)
from configs.options import (DEFAULT_PRESET, PRESET, Option, OptionError, clock, driver_options, flag,  # noqa: F401
                             integers, parse_only_exit, parse_options, positive, preset, slurm_time)

__all__ = ["ROOT", "Option", "OptionError", "parse_options", "driver_options", "preset", "integers", "flag",
           "slurm_time", "clock", "positive", "DEFAULT_PRESET", "PRESET", "parse_only_exit"]
