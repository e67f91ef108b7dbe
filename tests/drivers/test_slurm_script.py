"""make test-slurm (tests/slurm/run.sh) is safe on a real node: it ends only what it started, leaves the services
and /tmp as it found them, and requeues the task it means to. Read, not run (it needs root and minutes)."""
import os
import re

from tests.conftest import ROOT

SCRIPT = open(os.path.join(ROOT, "tests", "slurm", "run.sh")).read()


def test_it_ends_only_the_processes_it_started():
    for line in SCRIPT.splitlines():
        if re.search(r"\b(pkill|killall)\b", line):
            assert False, "ends processes by name, not by its own pid or job id: %r" % line.strip()
        if "pgrep" in line:
            assert "${JOB}" in line, line           # its own job's steps only
    assert re.search(r'kill "\$\(cat "\$WORK/\$d\.pid"\)"', SCRIPT)       # its daemons, by the pids they wrote


def test_it_leaves_the_services_and_the_tmp_folder_as_it_found_them():
    assert "WAS_ENABLED" in SCRIPT and "systemctl disable" in SCRIPT and "systemctl stop" in SCRIPT
    cleanup = SCRIPT[SCRIPT.index("cleanup() {"):SCRIPT.index("trap cleanup EXIT")]
    assert "restore_services" in cleanup and 'rm -rf "$WORK"' in cleanup


def test_it_requeues_task_3_after_task_3s_own_checkpoint():
    wait = SCRIPT[SCRIPT.index("B_RUN="):SCRIPT.index('scontrol requeue "${JOB}_3"')]
    assert "e.description == 'b'" in wait and '"$B_RUN.ckpt.json"' in wait and "*.ckpt.json" not in wait
