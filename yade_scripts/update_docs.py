"""Write every generated block of README.md and docs/*.md from the committed records (reports/blocks.py
markers, reports/pages.py GENERATORS): the tables and verdicts the docs quote, never typed by hand.

Usage: /usr/bin/python3 yade_scripts/update_docs.py [check=1]
check=1 writes nothing and exits 1 naming the pages whose blocks are stale (tests/reports/test_docs.py does the same).
Reads the records (no YADE); ~20 s.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag  # noqa: E402

from reports.blocks import DocError, fill  # noqa: E402
from reports.pages import generate as generate_block  # noqa: E402

OPTIONS = (Option("check", flag, False, "write nothing; exit 1 naming the stale pages"),)


def pages():
    return [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def main(argv):
    o = driver_options(argv, OPTIONS, "update_docs.py")
    made, stale = {}, []

    def generate(bid):
        if bid not in made:
            made[bid] = generate_block(bid)
        return made[bid]
    for path in pages():
        with open(path) as f:
            lines = f.read().split("\n")
        try:
            new = fill(lines, generate, os.path.relpath(path, ROOT))
        except DocError as e:
            sys.exit("update_docs.py: %s" % e)
        if new == lines:
            continue
        stale.append(os.path.relpath(path, ROOT))
        if not o.check:
            with open(path + ".part", "w") as f:
                f.write("\n".join(new))
            os.replace(path + ".part", path)
    print("%s: %s" % ("stale" if o.check else "written", ", ".join(stale) or "none"))
    if o.check and stale:
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
