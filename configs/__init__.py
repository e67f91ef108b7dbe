"""Scene configuration: TOML files in this folder, resolved and validated by :mod:`configs.params`; the study
tables' format (:mod:`configs.tables`), the drivers' options (:mod:`configs.options`) and the command line and
batch row of a run (:mod:`configs.cli`). ``ROOT`` is the repository (this folder's parent)."""
import os

from .params import CONFIG_DIR, ConfigError, Params, load_params, params_of, parse_overrides, parse_value

ROOT = os.path.dirname(CONFIG_DIR)

__all__ = ["ROOT", "CONFIG_DIR", "ConfigError", "Params", "load_params", "params_of", "parse_overrides", "parse_value"]
