"""Scene configuration: TOML files in this folder, resolved and validated by :mod:`configs.params`."""
from .params import CONFIG_DIR, ConfigError, Params, load_params, parse_overrides, parse_value

__all__ = ["CONFIG_DIR", "ConfigError", "Params", "load_params", "parse_overrides", "parse_value"]
