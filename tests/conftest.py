"""Shared fixtures. The repository root goes on sys.path here; YADE's path is set by engines.yade_env.

YADE has one scene per process: fixtures that build scenes reset O first. The tiny packing is prepared
once per test session into a temporary folder (about 5 s)."""
import os
import sys

import pytest

os.environ.setdefault("OMP_NUM_THREADS", "1")   # one thread: the tiny packing is the same every session
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from configs import load_params  # noqa: E402


def tiny_params(files=(), **over):
    """Params of the tiny preset with protocol files (relative to configs/) and dotted overrides."""
    over = {k.replace("__", "."): v for k, v in over.items()}
    over.setdefault("preset", "tiny")
    return load_params([os.path.join(ROOT, "configs", f) for f in files], over)


@pytest.fixture(scope="session")
def work_dir(tmp_path_factory):
    """Folder holding the session's packings and run files (configs' output.dir / packing_dir point here)."""
    return str(tmp_path_factory.mktemp("gouge"))


@pytest.fixture(scope="session")
def tiny_packing(work_dir):
    """(params, layer, meta) of the tiny packing, prepared once."""
    from engines import packing
    p = tiny_params(output__packing_dir=os.path.join(work_dir, "packings"))
    layer, meta, _ = packing.ensure_packing(p, ROOT, log=lambda *a: None)
    return p, layer, meta


def run_tiny(work_dir, files, name, **over):
    """Run a tiny scene to its end in this process; returns (params, run-file path)."""
    from engines import runner
    over.setdefault("output__packing_dir", os.path.join(work_dir, "packings"))
    over.setdefault("output__dir", os.path.join(work_dir, "runs"))
    over.setdefault("output__name", name)
    over.setdefault("output__overwrite", True)
    p = tiny_params(files, **over)
    return p, runner.run(p, ROOT, log=lambda *a: None)
