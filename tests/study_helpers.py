"""Helpers of the study-tool tests: a tiny table of rows and a yade-batch-like run of one line."""
import os
import subprocess

from tests.conftest import ROOT

ENV = dict(os.environ, OMP_NUM_THREADS="1")


def tiny_table(work_dir, name, rows):
    """A dry tiny table under work_dir: rows [(description, cycles, frequency)]; returns its path."""
    runs = os.path.join(work_dir, name + "_runs")
    table = os.path.join(work_dir, name + ".table")
    common = "tiny %s %s" % (runs, os.path.join(work_dir, "packings"))
    with open(table, "w") as f:
        f.write("description config preset output.dir output.packing_dir forcing.cycles forcing.frequency\n")
        for desc, cycles, freq in rows:
            f.write("%s configs/dry_cyclic.toml %s %g %g\n" % (desc, common, cycles, freq))
    return table


def run_line(table, line, wait=True):
    """Run one line of a table as yade-batch does (the finished process, or the live one with wait=False)."""
    env = dict(ENV, YADE_BATCH="%s:%d" % (table, line))
    cmd = ["yade", "-n", "-x", "yade_scripts/run.py"]
    if not wait:
        return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)


def full_config(keys, files=()):
    """A whole resolved config (every key of configs/base.toml, ``keys`` set) as a record stores it:
    what configs.params_of reads back. files: protocol TOMLs under configs/."""
    import os
    from configs import ROOT, load_params
    return load_params([os.path.join(ROOT, "configs", f) for f in files], dict(keys), physics_checks=False).flat
