"""The generated blocks of README.md and docs/*.md (reports/blocks.py): block id -> the function of the page's
module that writes it from the committed records. ``generate(block_id)`` runs one as a fresh clone would
(records only: study.entries records_only)."""
from reports import accuracy, clocks, map_tables, readme, results, stability
from study.draws import regime_rows

__all__ = ["GENERATORS", "generate", "current", "page_blocks"]

GENERATORS = {
    # README.md
    "verdict:paper": lambda: readme.verdict_lines("paper"),
    # docs/results.md
    "map:paper": lambda: results.map_lines("paper"),
    "map2:paper": lambda: map_tables.two_readings_lines(regime_rows("paper")),
    "map:small": lambda: results.map_lines("small"),
    "cost:paper": lambda: results.cost_lines("paper"),
    "thresholds:paper": lambda: results.threshold_lines("paper"),
    "thresholds:small": lambda: results.threshold_lines("small"),
    "dtcheck:paper": lambda: results.dt_check_lines("paper"),
    "closure:paper": lambda: results.closure_lines("paper"),
    "margins": results.margin_scan_lines,
    # docs/clocks.md
    "clocks:thickness_map": clocks.thickness_map_lines,
    "clocks:boundaries": clocks.thickness_boundary_lines,
    "clocks:status": clocks.clock_status_lines,
    "clocks:granfrix": clocks.granfrix_lambda_lines,
    "clocks:wave": clocks.clock_wave_lines,
    "clocks:thresholds": clocks.clock_threshold_lines,
    "clocks:lambda": clocks.clock_lambda_lines,
    "clocks:zeta": clocks.clock_zeta_lines,
    "clocks:steady": clocks.steady_lines,
    # docs/accuracy.md, docs/stability.md
    "accuracy:small": lambda: accuracy.accuracy_lines("small"),
    "accuracy:paper": lambda: accuracy.accuracy_lines("paper"),
    "stability:matrix": stability.stability_matrix_lines,
    "stability:coupling": stability.stability_coupling_lines,
}


def generate(block_id):
    """The lines of a generated block (GENERATORS), from the committed records alone (study.entries
    records_only): what a clone of the repository would write."""
    from study.entries import records_only
    with records_only():
        return GENERATORS[block_id]()


def current(block_id, text, cache):
    """The block's lines as its generator would write them now: ``text`` (its lines in the page) when docs/blocks.json
    says its code and inputs are unchanged since it was written and text is what was written (reports/cache.py), else
    generated again, its new key put in ``cache``."""
    from reports import cache as keys
    entry = cache.get(block_id)
    if entry and text is not None and entry["lines"] == keys.lines_sha(text) and \
            entry["digest"] == keys.digest([tuple(i) for i in entry["inputs"]]):
        return text
    lines, inputs = keys.traced(lambda: generate(block_id))
    cache[block_id] = dict(digest=keys.digest(inputs), lines=keys.lines_sha(lines), inputs=inputs)
    return lines


def page_blocks(lines, where="doc"):
    """{block id: its lines} of a page as they are (reports/blocks.py markers)."""
    from reports.blocks import blocks
    return {bid: lines[start:end] for bid, start, end in blocks(lines, where)}
