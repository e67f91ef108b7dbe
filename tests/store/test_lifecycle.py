"""The run file's lifecycle (store/lifecycle.py): every row of its decision table, and the plan read off the disk
calling only what the decision needs. No YADE, no simulation: milliseconds."""
import types

import pytest

from store import lifecycle


@pytest.mark.parametrize("exists, overwrite, undersampled, status, ckpt, action", [
    (False, False, False, "missing", False, "fresh"),
    (False, True, False, "missing", False, "fresh"),
    (True, True, True, "complete", True, "overwrite"),          # overwrite wins over every fact of the file
    (True, False, True, "complete", True, "supersede"),        # a sparse complete run is run again, not kept
    (True, False, False, "complete", True, "complete"),
    (True, False, False, "paused", True, "resume"),
    (True, False, False, "running", True, "resume"),           # running and unlocked: dead, resumed
    (True, False, False, "dead", False, "restart"),
    (True, False, False, "failed", False, "restart"),
])
def test_decide_follows_the_table(exists, overwrite, undersampled, status, ckpt, action):
    assert lifecycle.decide(exists, overwrite, undersampled, status, ckpt) == action


def test_every_action_is_reachable_and_named():
    seen = {lifecycle.decide(e, o, u, s, c) for e in (0, 1) for o in (0, 1) for u in (0, 1)
            for s in ("complete", "running") for c in (0, 1)}
    assert seen == set(lifecycle.ACTIONS)


def test_inspect_reads_only_what_the_decision_needs(tmp_path):
    """A missing file reads nothing; overwrite reads nothing else; a complete file is not asked for its checkpoint;
    a dead one is, and its checkpoint is the plan's."""
    calls = []

    def ckpt(path):
        calls.append("ckpt")
        return ("folder", {"k": 3})

    def sparse(path, p):
        calls.append("sparse")
        return False

    def status_of(value):
        def run_status(path):
            calls.append("status")
            return value
        return run_status
    p = types.SimpleNamespace(output=types.SimpleNamespace(overwrite=False))
    path = str(tmp_path / "r.h5")
    assert lifecycle.inspect(path, p, ckpt, sparse, status_of("complete")).action == "fresh" and calls == []
    open(path, "w").close()
    over = types.SimpleNamespace(output=types.SimpleNamespace(overwrite=True))
    assert lifecycle.inspect(path, over, ckpt, sparse, status_of("complete")).action == "overwrite" and calls == []
    done = lifecycle.inspect(path, p, ckpt, sparse, status_of("complete"))
    assert done.action == "complete" and done.checkpoint is None and calls == ["sparse", "status"]
    calls.clear()
    dead = lifecycle.inspect(path, p, ckpt, sparse, status_of("running"))
    assert dead.action == "resume" and dead.checkpoint == ("folder", {"k": 3}) and calls == ["sparse", "status", "ckpt"]
    assert "no process holds it" in lifecycle.plan(path, False, False, "running", None).note
