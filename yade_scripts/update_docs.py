"""Write every generated block of README.md and docs/*.md from the committed records (reports/blocks.py
markers, reports/pages.py GENERATORS): the tables and verdicts the docs quote, never typed by hand.

Usage: /usr/bin/python3 yade_scripts/update_docs.py [check=1] [all=1]
A block is written again only when the code or a file it read changed since it was written (its key in
docs/blocks.json: reports/cache.py), or its text was typed over; all=1 writes every block again (~4 CPU-min).
check=1 writes nothing and exits 1 naming the pages whose blocks are stale (tests/reports/test_docs.py does the same).
Reads the records (no YADE).
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag  # noqa: E402

from reports.blocks import DocError, fill  # noqa: E402
from reports import cache as block_keys  # noqa: E402
from reports.pages import current, page_blocks  # noqa: E402

OPTIONS = (Option("check", flag, False, "write nothing; exit 1 naming the stale pages"),
           Option("all", flag, False, "generate every block again, whatever its key says"))


def pages():
    return [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def main(argv):
    o = driver_options(argv, OPTIONS, "update_docs.py")
    made, stale = {}, []
    keys = {} if o.all else block_keys.load()
    for path in pages():
        with open(path) as f:
            lines = f.read().split("\n")
        where = os.path.relpath(path, ROOT)
        try:
            now = page_blocks(lines, where)

            def generate(bid):
                if bid not in made:
                    made[bid] = current(bid, now.get(bid), keys)
                return made[bid]
            new = fill(lines, generate, where)
        except DocError as e:
            sys.exit("update_docs.py: %s" % e)
        if new == lines:
            continue
        stale.append(where)
        if not o.check:
            with open(path + ".part", "w") as f:
                f.write("\n".join(new))
            os.replace(path + ".part", path)
    if not o.check:
        block_keys.save(keys)
    print("%s: %s" % ("stale" if o.check else "written", ", ".join(stale) or "none"))
    if o.check and stale:
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
