"""Replace the regime tables of docs/results.md with what figures/regimes.py prints now.

The tables it replaces are found by their header lines (HEADERS: the P(mode) table, the map beside
the paper's, the threshold sensitivity table, the shakedown table, the cost by table): in the document the first table with
a header (later ones belong to other presets or older sweeps), in regimes.py's output the only one; the
cost line is the last line starting "cost:" above the P(mode) table. Prose around them is left alone:
read it again after the tables change.

Usage: /usr/bin/python3 figures/update_results_doc.py preset=paper [doc=docs/results.md]
"""
import os
import subprocess
import sys

from common import ROOT, figure_options  # noqa: E402
from bootstrap import Option  # noqa: E402 (common put the repository on sys.path)

HEADERS = ("| protocol | pair | tau = 0 | start |",                 # P(mode | protocol, frequency)
           "| f [Hz] | paper (Sec. 3.1) |",                         # the map beside the paper's
           "| protocol | pair | tau = 0 | f [Hz] | dt/t_crit |",     # failure against the velocity threshold
           "| protocol | pair | f [Hz] | packing | cycles run |",     # run through without the stop rule
           "| table | part | runs |")                                # the cost by table


class DocError(ValueError):
    """A block the document or regimes.py's output lacks (named in the message)."""


def _block(lines, head, where, first=False):
    """(start, end) of the table whose header line starts with ``head`` (end: first line not a row): the
    only one, or with ``first`` the first one."""
    starts = [k for k, line in enumerate(lines) if line.startswith(head)]
    if not starts or (len(starts) > 1 and not first):
        raise DocError("%s: %d tables start with %r (need %s)" % (where, len(starts), head,
                                                                  "one" if first else "exactly one"))
    end = starts[0]
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    return starts[0], end


def replace_tables(doc, out, where="doc"):
    """``doc`` (lines) with its cost line and HEADERS tables replaced by those of ``out`` (regimes.py's lines)."""
    doc = list(doc)
    cost = [line for line in out if line.startswith("cost:")]
    table = _block(doc, HEADERS[0], where, first=True)[0]
    at = [k for k, line in enumerate(doc[:table]) if line.startswith("cost:")]
    if len(cost) != 1 or not at:
        raise DocError("%s: need a 'cost:' line above the P(mode) table and one in regimes.py's output "
                       "(found %d, %d)" % (where, len(at), len(cost)))
    doc[at[-1]] = cost[0]
    for head in HEADERS:
        i, j = _block(doc, head, where, first=True)
        oi, oj = _block(out, head, "regimes.py output")
        doc[i:j] = out[oi:oj]
    return doc


def main(preset, doc):
    out = subprocess.run([sys.executable, os.path.join(ROOT, "figures", "regimes.py"), "preset=" + preset],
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
    o = figure_options(sys.argv[1:], "update_results_doc.py", [Option("doc", str, "docs/results.md", "the document to update")])
    try:
        main(o.preset, o.doc)
    except DocError as e:
        sys.exit("update_results_doc.py: %s" % e)
