"""Generated blocks inside README.md and docs/*.md: text a script writes from the records, never typed.

A block is delimited by two HTML comments (invisible when the page is rendered)::

    <!-- generated: <block id> -->
    ...lines written by reports/pages.py GENERATORS[<block id>]...
    <!-- end generated -->

``yade_scripts/update_docs.py`` rewrites every block from the committed records; tests/reports/test_docs.py fails when a
block differs from what its generator writes now (a record added, a default changed, a table typed over).
No YADE.
"""
import re

__all__ = ["BEGIN", "END", "DocError", "blocks", "fill"]

BEGIN = re.compile(r"^<!-- generated: (?P<id>[\w.:-]+) -->$")
END = "<!-- end generated -->"


class DocError(ValueError):
    """A block without its end, an unknown block id (named in the message)."""


def blocks(lines, where="doc"):
    """[(block id, first line of its body, line of its end marker)] of a page's lines."""
    out, open_ = [], None
    for k, line in enumerate(lines):
        m = BEGIN.match(line.strip())
        if m:
            if open_ is not None:
                raise DocError("%s:%d: block %r opens inside block %r" % (where, k + 1, m.group("id"), open_[0]))
            open_ = (m.group("id"), k + 1)
        elif line.strip() == END:
            if open_ is None:
                raise DocError("%s:%d: an end marker without its block" % (where, k + 1))
            out.append(open_ + (k,))
            open_ = None
    if open_ is not None:
        raise DocError("%s: block %r has no end marker (%s)" % (where, open_[0], END))
    return out


def fill(lines, generate, where="doc"):
    """The page's lines with every block's body replaced by generate(block id) (a list of lines);
    generate raises KeyError for an unknown id, reported as DocError naming the page."""
    out, last = [], 0
    for bid, start, end in blocks(lines, where):
        try:
            body = generate(bid)
        except KeyError:
            raise DocError("%s: unknown generated block %r" % (where, bid)) from None
        out += lines[last:start] + list(body)
        last = end
    return out + lines[last:]
