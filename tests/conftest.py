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


# ---- the ``yade`` marker: tests that boot YADE (in process or as a yade subprocess); ``make test-fast`` runs
# the others (-m "not yade"). A test needs YADE when its source, a helper of its module it calls or a fixture it
# uses (transitively) names one of YADE_WORDS.
YADE_WORDS = ("engines", "run_tiny", "tiny_packing", '"yade"', "'yade'", "yade_scripts/run.py", "yade-batch",
              "yade_env", "run_line", "-x")


def _source(obj):
    import inspect
    try:
        return inspect.getsource(obj)
    except (OSError, TypeError):
        return ""


def _needs_yade(func, module, seen):
    if func in seen:
        return False
    seen.add(func)
    text = _source(func)
    if any(w in text for w in YADE_WORDS):
        return True
    import re
    for name in set(re.findall(r"\b([A-Za-z_]\w*)\(", text)):
        helper = getattr(module, name, None)
        if callable(helper) and getattr(helper, "__module__", None) == module.__name__ and \
                _needs_yade(helper, module, seen):
            return True
    return False


def pytest_collection_modifyitems(config, items):
    for item in items:
        seen = set()
        need = _needs_yade(item.function, item.module, seen)
        defs = getattr(getattr(item, "_fixtureinfo", None), "name2fixturedefs", {})
        for name in item.fixturenames:
            for fd in defs.get(name, ()):
                mod = __import__(fd.func.__module__, fromlist=["_"])
                need = need or _needs_yade(fd.func, mod, seen)
        if need:
            item.add_marker(pytest.mark.yade)
