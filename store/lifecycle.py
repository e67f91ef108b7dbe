"""What a run does with the run file already at its path, decided without YADE (engines/runner.py executes it
while it holds the run's lock, so an unfinished file there is a dead run).

``decide`` is the rule, on facts alone:

| the file at the path | ``output.overwrite`` | decision |
|---|---|---|
| none | either | ``fresh``: a new run file |
| any | true | ``overwrite``: its checkpoints dropped, a new run file over it |
| samples sparser than the config asks now | false | ``supersede``: moved to superseded/, a new run file |
| complete | false | ``complete``: nothing to run (engines.runner.RunComplete) |
| unfinished, with a checkpoint that verifies | false | ``resume`` from it |
| unfinished, no checkpoint | false | ``restart``: it and its checkpoints removed, a new run file |

``plan(path, overwrite, undersampled, status, checkpoint)`` returns the decision with the log line that says why;
``inspect`` gathers the facts from disk for one run. Nothing here writes.
"""
import os
from dataclasses import dataclass

__all__ = ["ACTIONS", "Plan", "decide", "plan", "inspect"]

ACTIONS = ("fresh", "overwrite", "supersede", "complete", "resume", "restart")


@dataclass(frozen=True)
class Plan:
    """A run file's fate: ``action`` (one of ACTIONS), ``path``, the checkpoint to resume from (its folder and
    state, resume only) and ``note``, the line the runner logs."""
    action: str
    path: str
    checkpoint: tuple = None
    note: str = ""


def decide(exists, overwrite, undersampled, status, has_checkpoint):
    """The action (module docstring's table) for a run file: exists, output.overwrite, sampled sparser than asked,
    its status (store.status.run_status) and whether a verified checkpoint exists."""
    if not exists:
        return "fresh"
    if overwrite:
        return "overwrite"
    if undersampled:
        return "supersede"
    if status == "complete":
        return "complete"
    return "resume" if has_checkpoint else "restart"


def plan(path, overwrite, undersampled, status, checkpoint):
    """Plan of the run file at path; checkpoint: (folder, state) of its newest verified checkpoint, or None."""
    action = decide(os.path.exists(path), overwrite, undersampled, status, checkpoint is not None)
    notes = {
        "fresh": "",
        "overwrite": "run file %s exists: output.overwrite, starting it again" % path,
        "supersede": "run file %s samples sparser than its config asks now: to superseded/, started again" % path,
        "complete": "run file %s is complete; pass output.overwrite=true to run it again" % path,
        "resume": "resuming %s" % os.path.basename(path),
        "restart": "run file %s is unfinished (%s) with no checkpoint to resume from: starting it again"
                   % (path, "dead: its last status 'running', no process holds it" if status == "running" else status),
    }
    return Plan(action, path, checkpoint if action == "resume" else None, notes[action])


def inspect(path, p, latest_checkpoint, undersampled, run_status):
    """The plan of Params p's run file at path, its facts read from disk: latest_checkpoint(path) -> (folder, state)
    or None (engines/checkpoint.py latest), undersampled(path, p) -> bool and run_status(path) -> str
    (store/status.py), each called only when the decision needs it."""
    if not os.path.exists(path):
        return plan(path, p.output.overwrite, False, "missing", None)
    if p.output.overwrite:
        return plan(path, True, False, "", None)
    if undersampled(path, p):
        return plan(path, False, True, "", None)
    status = run_status(path)
    return plan(path, False, False, status, None if status == "complete" else latest_checkpoint(path))
