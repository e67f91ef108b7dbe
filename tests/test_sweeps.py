"""A sweep table knows which of its jobs are done; reruns and SLURM arrays take only the rest."""
import os
import subprocess
import sys

from tests.conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
import sweep_status  # noqa: E402


def test_status_and_slurm_array_list_only_unfinished_jobs(work_dir, tiny_packing):
    runs = os.path.join(work_dir, "sweep_runs")
    table = os.path.join(work_dir, "sweep.table")
    common = "tiny 0.25 %s %s" % (runs, os.path.join(work_dir, "packings"))
    with open(table, "w") as f:
        f.write("description config preset forcing.cycles output.dir output.packing_dir forcing.frequency\n"
                "a configs/dry_cyclic.toml %s 1\n"
                "b configs/dry_cyclic.toml %s 2\n" % (common, common))
    env = dict(os.environ, YADE_BATCH=table + ":2", OMP_NUM_THREADS="1")
    subprocess.run(["yade", "-n", "-x", "yade_scripts/run.py"], cwd=ROOT, env=env, check=True, capture_output=True)
    st = {desc: s for _, desc, s, _ in sweep_status.status(table)}
    assert st == {"a": "complete", "b": "missing"}
    out = subprocess.run([sys.executable, "yade_scripts/slurm_array.py", table], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    assert "#SBATCH --array=3\n" in out and "YADE_BATCH=%s:$SLURM_ARRAY_TASK_ID" % table in out
    # rerunning the done job is a no-op that succeeds (yade-batch reruns of a sweep skip it)
    again = subprocess.run(["yade", "-n", "-x", "yade_scripts/run.py"], cwd=ROOT, env=env, capture_output=True,
                           text=True)
    assert again.returncode == 0 and "is complete" in again.stdout
