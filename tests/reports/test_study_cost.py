"""What a study cost, from its records (reports/study_cost.py): each record once, each start's making once, another
study's records left out."""
import types

import pytest


def test_each_record_and_each_start_counts_once_and_another_studys_not_at_all(monkeypatch, tmp_path):
    import reports.study_cost as sc
    paths = {k: str(tmp_path / (k + ".npz")) for k in ("a", "b", "c", "slid", "paper")}
    for p in paths.values():
        open(p, "w").close()
    attrs = {paths["a"]: dict(wall_seconds=100.0, start_state="s1", hold_seconds=50.0),
             paths["b"]: dict(wall_seconds=200.0, start_state="s1", hold_seconds=50.0,    # the same start: once
                              superseded_seconds=30.0, superseded_makings=[["s2", 40.0]]),
             paths["c"]: dict(wall_seconds=10.0),
             paths["slid"]: dict(wall_seconds=7.0),                                       # a hold that slid
             paths["paper"]: dict(wall_seconds=1e6)}
    rows = {"t1": [(paths["a"], None), (paths["b"], None), (paths["paper"], None)],
            "t2": [(paths["a"], None), (str(tmp_path / "none.npz"), paths["slid"]), (paths["c"], None)]}
    monkeypatch.setattr(sc, "entries", lambda tables, root: [types.SimpleNamespace(record=r, hold_record=h)
                                                             for r, h in rows[tables[0]]])
    monkeypatch.setattr(sc, "_attrs", lambda path: attrs[path])
    got = sc.spent_seconds(["t1", "t2"], "root", exclude={paths["paper"]})
    assert got["t1"] == pytest.approx(100 + 50 + 200 + 30 + 40)
    assert got["t2"] == pytest.approx(7 + 10)          # a: under t1 already; the missing record: nothing
