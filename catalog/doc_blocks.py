"""Generated tables inside the docs: find a table by its header line and put a script's fresh one in its place,
prose around it untouched (yade_scripts/update_results_doc.py). No YADE."""

__all__ = ["HEADERS", "DocError", "replace_tables"]


HEADERS = ("| protocol | pair | tau = 0 | start |",                 # P(mode | protocol, frequency)
           "| f [Hz] | paper (Sec. 3.1) |",                         # the map beside the paper's
           "| protocol | pair | tau = 0 | f [Hz] | dt/t_crit |",     # failure against the velocity threshold
           "| protocol | pair | f [Hz] | packing | cycles run |",     # run through without the stop rule
           "| table | part | runs |")                                # the cost by table


class DocError(ValueError):
    """A block the document or regime_map.py's output lacks (named in the message)."""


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
    """``doc`` (lines) with its cost line and HEADERS tables replaced by those of ``out`` (regime_map.py's lines)."""
    doc = list(doc)
    cost = [line for line in out if line.startswith("cost:")]
    table = _block(doc, HEADERS[0], where, first=True)[0]
    at = [k for k, line in enumerate(doc[:table]) if line.startswith("cost:")]
    if len(cost) != 1 or not at:
        raise DocError("%s: need a 'cost:' line above the P(mode) table and one in regime_map.py's output "
                       "(found %d, %d)" % (where, len(at), len(cost)))
    doc[at[-1]] = cost[0]
    for head in HEADERS:
        i, j = _block(doc, head, where, first=True)
        oi, oj = _block(out, head, "regime_map.py output")
        doc[i:j] = out[oi:oj]
    return doc
