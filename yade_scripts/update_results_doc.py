"""Replace the regime tables of docs/results.md with what yade_scripts/regime_map.py prints now.

The tables it replaces are found by their header lines (HEADERS: the P(mode) table, the map beside
the paper's, the threshold sensitivity table, the shakedown table, the cost by table): in the document the first table with
a header (later ones belong to other presets or older sweeps), in regime_map.py's output the only one; the
cost line is the last line starting "cost:" above the P(mode) table. Prose around them is left alone:
read it again after the tables change.

Usage: /usr/bin/python3 yade_scripts/update_results_doc.py preset=paper [doc=docs/results.md]
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402
from bootstrap import Option  # noqa: E402
from catalog.doc_blocks import DocError, replace_tables  # noqa: E402


def main(preset, doc):
    out = subprocess.run([sys.executable, os.path.join(ROOT, "yade_scripts", "regime_map.py"), "preset=" + preset],
                         cwd=ROOT, capture_output=True, text=True, check=True).stdout.splitlines()
    path = doc if os.path.isabs(doc) else os.path.join(ROOT, doc)
    with open(path) as fh:
        lines = fh.read().splitlines()
    new = replace_tables(lines, out, os.path.relpath(path, ROOT))
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write("\n".join(new) + "\n")
    os.replace(tmp, path)
    print("%s: tables replaced (%s)" % (os.path.relpath(path, ROOT), next(l for l in new if l.startswith("cost:"))))


if __name__ == "__main__":
    o = driver_options(sys.argv[1:], (PRESET, Option("doc", str, "docs/results.md", "the document to update")),
                       "update_results_doc.py")
    try:
        main(o.preset, o.doc)
    except DocError as e:
        sys.exit("update_results_doc.py: %s" % e)
