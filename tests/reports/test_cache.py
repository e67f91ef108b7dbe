"""The generated blocks' keys (reports/cache.py): a traced generator's inputs are the files it read, tested for or
listed under the repository's committed folders, and its digest changes when one of them changes, appears or
goes, and not when a file outside them does."""
import os

from reports import cache


def test_the_digest_follows_what_the_generator_read(tmp_path, monkeypatch):
    monkeypatch.setattr(cache, "ROOT", str(tmp_path))
    monkeypatch.setattr(cache, "_code", "code")
    (tmp_path / "results").mkdir()
    rec, other, gone = tmp_path / "results" / "a.json", tmp_path / "elsewhere.txt", tmp_path / "results" / "b.json"
    rec.write_text("1")
    other.write_text("x")

    def generator():
        with open(rec) as f, open(other) as g:
            return [f.read() + g.read(), str(os.path.exists(gone))]
    lines, inputs = cache.traced(generator)
    assert lines == ["1x", "False"]
    assert inputs == [("file", "results/a.json"), ("file", "results/b.json")]     # not elsewhere.txt
    key = cache.digest(inputs)
    other.write_text("y")
    assert cache.digest(inputs) == key                       # outside the committed folders: no input
    rec.write_text("2")
    assert cache.digest(inputs) != key                       # an input's content
    rec.write_text("1")
    assert cache.digest(inputs) == key
    gone.write_text("now here")
    assert cache.digest(inputs) != key                       # a file it looked for appeared


def test_tracing_leaves_the_builtins_as_they_were():
    import builtins
    import glob
    before = (builtins.open, os.path.exists, os.listdir, glob.glob)
    cache.traced(lambda: ["x"])
    assert (builtins.open, os.path.exists, os.listdir, glob.glob) == before
