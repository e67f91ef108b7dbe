"""The generated blocks of README.md and docs/*.md (reports/blocks.py): block id -> the function of the page's
module that writes it from the committed records. ``generate(block_id)`` runs one as a fresh clone would
(records only: study.entries records_only)."""
from analysis import regimes
from reports import accuracy, clocks, readme, results, stability
from study.draws import regime_rows

__all__ = ["GENERATORS", "generate"]

GENERATORS = {
    # README.md
    "verdict:paper": lambda: readme.verdict_lines("paper"),
    # docs/results.md
    "map:paper": lambda: results.map_lines("paper"),
    "map2:paper": lambda: regimes.two_readings_lines(regime_rows("paper")),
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
