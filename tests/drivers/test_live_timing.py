"""benchmarks/live_timing.py (benchmarks/live_timing.py) times a running yade process through its prompt and leaves it as it was."""
import os
import re
import subprocess
import sys
import time

import pytest

from tests.conftest import ROOT

from benchmarks import live_timing

SPIN = """
O.bodies.append([sphere((0, 0, 0), 1e-3), sphere((2.1e-3, 0, 0), 1e-3)])
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()], label="contacts"),
             NewtonIntegrator(gravity=(0, -9.81, 0), label="newton")]
O.dt = 1e-6
O.run()
import time
time.sleep(120)
"""


@pytest.fixture
def spinning_yade(tmp_path):
    """Log path of a yade process stepping a two-grain scene until killed."""
    script, log = tmp_path / "spin.py", tmp_path / "spin.log"
    script.write_text(SPIN)
    with open(log, "w") as out:
        proc = subprocess.Popen(["yade", "-n", "-x", str(script)], stdout=out, stderr=subprocess.STDOUT,
                                env=dict(os.environ, OMP_NUM_THREADS="1"))
    try:
        for _ in range(300):
            if live_timing.PROMPT.search(log.read_text(errors="replace")):
                break
            time.sleep(0.1)
        yield str(log)
    finally:
        proc.kill()
        proc.wait()


def test_live_timing_measures_a_running_yade_and_turns_its_timing_off_again(spinning_yade):
    prompt = live_timing.Prompt(*live_timing.prompt_of(spinning_yade))
    try:
        m = live_timing.measure(prompt, 1.0)
        after = prompt.run("_ = print(%s['o'].timingEnabled, %s['o'].iter)" % (live_timing.STATE, live_timing.STATE))
    finally:
        prompt.close()
    assert m["steps"] > 100
    assert m["names"] == ["ForceResetter", "InsertionSortCollider", "contacts", "newton"]
    assert all(ns >= 0 for ns in m["ns"]) and 0 < 1e-9 * sum(m["ns"]) <= m["wall_s"]
    skew = m["read_steps"] + 1                               # steps taken while the counters were read
    assert 0 <= m["read_steps"] < m["steps"] / 10
    assert abs(m["calls"][m["names"].index("newton")] - m["steps"]) <= skew
    enabled, it = after.split()
    assert enabled == "False" and int(it) > m["steps"]       # the run went on, untimed
    rows = live_timing.table(m)
    assert re.match(r"\d+ steps in [\d.]+ s: [\d.]+ ms/step", rows[0]) and len(rows) == 3 + 4 + 1


def test_live_timing_refuses_a_log_without_a_prompt_in_one_line(tmp_path):
    log = tmp_path / "x.log"
    log.write_text("Welcome to Yade\n")
    for path, words in ((str(log), "not a yade log"), (str(tmp_path / "none.log"), "cannot read")):
        out = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "live_timing.py"), "log=" + path],
                             capture_output=True, text=True, timeout=60)
        assert out.returncode == 1 and words in out.stderr and path in out.stderr
        assert len(out.stderr.strip().splitlines()) == 1
