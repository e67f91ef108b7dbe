"""The one place that makes YADE importable from plain ``/usr/bin/python3`` (Debian's yade-double build).

Inside ``yade`` the module is already imported and nothing changes. Import YADE names from here:
``from engines.yade_env import O, utils, wrapper``.
"""
import sys

YADE_PY = "/usr/lib/x86_64-linux-gnu/yade-double/py"

try:
    import yade
except ImportError:
    sys.path.insert(1, YADE_PY)
    import yade

import yade.config
from yade import Matrix3, Vector3, utils, wrapper
from yade.wrapper import Omega

O = Omega()
VERSION = yade.config.version

__all__ = ["yade", "utils", "wrapper", "O", "VERSION", "Matrix3", "Vector3"]
