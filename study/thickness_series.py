"""The thickness series' map read from its records (configs/sweeps/thickness_map.table; docs/clocks.md): its
draws (study/draws.py regime_rows), their cells with the clocks they are tested to collapse on
(analysis/thickness.py), and results/thickness/regime_map.csv. Pure: no YADE.
"""
import os

from analysis import thickness
from study import clock_records
from store import records
from study.draws import regime_rows
from configs import ROOT, load_params

__all__ = ["TABLE", "CSV", "C_WAVE", "rows", "series_cells", "csv_text"]

TABLE = clock_records.MAP_TABLE
CSV = os.path.join(ROOT, "results", "thickness", "regime_map.csv")
C_WAVE = 1650.0   # m/s: the layer's phase speed at 48 d, 1 kHz (1.61-1.70 km/s; docs/results.md, "Mode III and the
#                   layer's resonance"), the f h/c axis's c at a thickness whose wave clock is not measured


def rows(keep=None):
    """analysis/regimes.py rows of every recorded draw of the thickness series, its map's and its Mode III test's
    (48 d: the paper study's), or of those whose config keep (config -> bool) keeps."""
    return regime_rows(None, [t for t in clock_records.MAP_TABLES if os.path.exists(t)], keep)


def series_cells():
    """analysis/thickness.py cells of the series with f zeta_v (zeta_v per h from results/clocks.csv's readings,
    analysis/thickness.py zeta_by_h) and f h / c (c per h: the wave clock's, study/clock_records.py
    wave_speed_by_h, else C_WAVE)."""
    p = load_params([], {"preset": "paper"})
    zeta = thickness.zeta_by_h(clock_records.csv_rows())
    rs = rows()
    c = {round(r["h_over_d"]): C_WAVE for r in rs}
    c.update(clock_records.wave_speed_by_h())
    return thickness.cells(rs, zeta, p.t0, p.d, c)


def csv_text(cs):
    """results/thickness/regime_map.csv's text of cells cs (analysis/thickness.py CELL_FIELDS)."""
    return records.csv_text(thickness.CELL_FIELDS, cs)
