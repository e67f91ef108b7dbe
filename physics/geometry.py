"""Grain sizes and the initial (loose) layout of a periodic 2D gouge layer between two rough walls.

Pure numpy, no YADE: the scene module turns these arrays into bodies. Lengths in metres.

Layout along y (cell periodic in x with length L, and in y with a gap so the walls never meet):
bottom wall row (centres on y = y_bottom), gouge above it, top wall row above the gouge. Two kinds of
each (docs/preparation.md): walls ``layer.walls`` = "uniform" (grains drawn like the gouge's, rescaled to
tile L) or "alternating" (GranFrix's 2x/1x rows); gouge by ``prep.kind`` = "compaction" (loose jittered
lattice, compacted by the wall) or "granfrix" (GranFrix's draped rows, settled under a body force).
Wall grains touch their neighbours along their centre line, so no gouge grain can cross that line and
the layer between the two centre lines is well defined (see :func:`layer_porosity`).
"""
import math

import numpy as np

from physics.paper import PHI0

__all__ = ["truncated_gaussian_diameters", "wall_row", "alternating_wall_row", "WALL_ROWS", "gouge_count",
           "loose_lattice", "draped_rows", "layer_porosity", "disk_area_below", "LayerLayout", "layout",
           "layout_loose", "layout_draped", "LAYOUTS"]


def truncated_gaussian_diameters(rng, n, d, std_over_d, clip):
    """n diameters [m] from a Gaussian (mean d, std std_over_d*d) truncated to d(1 +- clip), by rejection."""
    out = np.empty(0)
    lo, hi = d * (1 - clip), d * (1 + clip)
    if std_over_d == 0 or clip == 0:
        return np.full(n, d)
    while out.size < n:
        draw = rng.normal(d, std_over_d * d, size=2 * (n - out.size) + 8)
        out = np.concatenate([out, draw[(draw >= lo) & (draw <= hi)]])
    return out[:n]


def wall_row(rng, length, d, std_over_d, clip):
    """Diameters and x-centres of a row of touching grains that exactly tiles the periodic length.

    Diameters are drawn like the gouge's and rescaled by a common factor so that they sum to length."""
    n = max(int(round(length / d)), 3)
    dia = truncated_gaussian_diameters(rng, n, d, std_over_d, clip)
    dia *= length / dia.sum()
    x = np.cumsum(dia) - 0.5 * dia
    return dia, x


def alternating_wall_row(rng, length, d, std_over_d, clip, first_double=True):
    """Row of touching wall grains whose diameters alternate 2x and 1x a draw of the gouge distribution,
    closed across the periodic boundary (GranFrix init.f90, INITBOUND).

    Grains are added left to right, each touching the previous one, starting with a 2x grain centred at
    x = 0 (``first_double``; the top row continues the bottom row's parity in GranFrix). When the next
    grain would not fit in the gap g left before the first grain's periodic image: if g is under the
    smallest diameter d(1 - clip) the previous grain grows by g/2 (its centre moves by g/2), otherwise a
    last grain of diameter g closes the row. Pockets between 2x grains are about d/2 deep."""
    lo = d * (1 - clip)
    dia, x = [], []
    k = 0 if first_double else 1
    while True:
        draw = truncated_gaussian_diameters(rng, 1, d, std_over_d, clip)[0] * (2.0 if k % 2 == 0 else 1.0)
        k += 1
        if not dia:
            dia.append(draw)
            x.append(0.0)
            continue
        gap = length - (x[-1] + 0.5 * dia[-1]) - 0.5 * dia[0]
        if draw > gap:
            if gap < lo:
                x[-1] += 0.5 * gap
                dia[-1] += gap
            else:
                x.append(x[-1] + 0.5 * dia[-1] + 0.5 * gap)
                dia.append(gap)
            break
        x.append(x[-1] + 0.5 * dia[-1] + 0.5 * draw)
        dia.append(draw)
    return np.array(dia), np.array(x) % length


WALL_ROWS = {"uniform": wall_row, "alternating": alternating_wall_row}


def gouge_count(length, h, d, std_over_d, clip, porosity, rng, wall_area_half=0.0):
    """Number of grains whose disks, with the wall halves facing in, fill length x h at the given porosity."""
    sample = truncated_gaussian_diameters(rng, 4096, d, std_over_d, clip)
    mean_area = np.mean(np.pi * sample ** 2 / 4)
    return int(round(((1 - porosity) * length * h - wall_area_half) / mean_area))


def loose_lattice(rng, dia, length, y0, d_max, jitter):
    """Centres of grains with diameters dia on a square lattice of spacing (1+jitter) d_max above y0.

    Returns (x, y) arrays and the top of the lattice [m]. Each centre is moved randomly by up to half the
    free space jitter*d_max/2 so that no two grains touch and the packing does not crystallise."""
    s = (1 + jitter) * d_max
    nx = max(int(length // s), 1)
    s_x = length / nx
    n = dia.size
    ny = int(math.ceil(n / nx))
    i = np.arange(n)
    free_x = 0.5 * (s_x - d_max)
    free_y = 0.5 * (s - d_max)
    x = (i % nx + 0.5) * s_x + rng.uniform(-free_x, free_x, n)
    y = y0 + (i // nx + 0.5) * s + rng.uniform(-free_y, free_y, n)
    return x, y, y0 + ny * s


def layer_porosity(h, length, gouge_area, wall_area_half):
    """2D porosity between the wall centre lines: 1 - (gouge disks + the halves of wall disks facing in)/(L h).

    gouge_area: sum of pi r^2 of the gouge [m2]; wall_area_half: (sum over both walls of pi r^2)/2 [m2]."""
    return 1.0 - (gouge_area + wall_area_half) / (length * h)


class LayerLayout:
    """Arrays describing a freshly generated layer (before compaction)."""

    def __init__(self, length, bottom, top, gouge, cell_height):
        self.length = length
        self.bottom = bottom     # (dia, x, y)
        self.top = top
        self.gouge = gouge
        self.cell_height = cell_height

    @property
    def gouge_area(self):
        return float(np.sum(np.pi * self.gouge[0] ** 2 / 4))

    @property
    def wall_area_half(self):
        return 0.5 * float(np.sum(np.pi * self.bottom[0] ** 2 / 4) + np.sum(np.pi * self.top[0] ** 2 / 4))


def draped_rows(rng, length, y_floor, solid_area, d, std_over_d, clip, y_max):
    """Grains placed in rows without overlap until their area exceeds solid_area (GranFrix generate.f90,
    PARTGEN): each row runs left to right, grains touching along x; a grain of radius r spanning
    [x - r, x + r] sits at r above the highest top edge of the previous row's grains centred in that span
    (the first row on the flat line y_floor). Rows do not wrap across the periodic boundary.

    Returns (diameters, x, y) [m]; raises ValueError if the pile would pass y_max."""
    dia, xs, ys = [], [], []
    prev_x, prev_top = np.array([0.0, length]), np.array([y_floor, y_floor])
    row_x, row_top = [], []
    edge, area = 0.0, 0.0
    while area <= solid_area:
        di = truncated_gaussian_diameters(rng, 1, d, std_over_d, clip)[0]
        r = 0.5 * di
        if edge + di > length:                 # new row, draped over the one just finished
            prev_x, prev_top = np.array(row_x), np.array(row_top)
            row_x, row_top, edge = [], [], 0.0
        x = edge + r
        under = (prev_x >= x - r) & (prev_x <= x + r)
        if under.any():
            highest = prev_top[under].max()
        else:                                  # no centre under the span: the nearest grain carries it
            highest = prev_top[np.argmin(np.abs(prev_x - x))]
        y = highest + r
        if y + r > y_max:
            raise ValueError("draped rows reach the top wall: the box is too short for the grains")
        dia.append(di)
        xs.append(x)
        ys.append(y)
        row_x.append(x)
        row_top.append(y + r)
        edge = x + r
        area += np.pi * r * r
    return np.array(dia), np.array(xs), np.array(ys)


def _walls(p, rng):
    g = p.grains
    row = WALL_ROWS[p.layer.walls]
    bottom = row(rng, p.length, g.d, g.size_std_over_d, g.size_clip)
    kw = {"first_double": bottom[0].size % 2 == 0} if p.layer.walls == "alternating" else {}
    top = row(rng, p.length, g.d, g.size_std_over_d, g.size_clip, **kw)
    half = 0.5 * float(np.sum(np.pi * bottom[0] ** 2 / 4) + np.sum(np.pi * top[0] ** 2 / 4))
    return bottom, top, half


def layout_loose(p, rng, target_porosity=PHI0, jitter=0.2):
    """Loose square-lattice layer for ``prep.kind = "compaction"`` (the wall then compacts it).

    target_porosity (paper Table 1: phi0 ~ 0.185) only sets how many grains fill h_over_d*d once dense;
    jitter is the free gap of the loose lattice as a fraction of d_max."""
    g = p.grains
    length = p.length
    (bdia, bx), (tdia, tx), half = _walls(p, rng)
    w_max = max(p.d_max, bdia.max(), tdia.max()) if p.layer.walls != "uniform" else p.d_max
    y_bottom = 0.5 * w_max
    n = gouge_count(length, p.h, g.d, g.size_std_over_d, g.size_clip, target_porosity, rng, half)
    gdia = truncated_gaussian_diameters(rng, n, g.d, g.size_std_over_d, g.size_clip)
    gx, gy, y_lattice_top = loose_lattice(rng, gdia, length, y_bottom + 0.5 * w_max, p.d_max, jitter)
    y_top = y_lattice_top + 0.5 * w_max + jitter * p.d_max
    # the cell is periodic in y too: leave at least one loose-layer height of empty space above the top wall
    cell_height = 2.0 * (y_top + w_max)
    return LayerLayout(length, (bdia, bx, np.full(bdia.size, y_bottom)), (tdia, tx, np.full(tdia.size, y_top)),
                       (gdia, gx, gy), cell_height)


def layout_draped(p, rng):
    """GranFrix's initial layer for ``prep.kind = "granfrix"``: grains in draped rows (:func:`draped_rows`)
    until their area, with the inner wall halves, fills (1 - prep.fill_porosity) L h; the top wall at
    prep.box_ratio h above the bottom wall line (GranFrix gran.init: boxy/boxfy = 150/96)."""
    g = p.grains
    length = p.length
    (bdia, bx), (tdia, tx), half = _walls(p, rng)
    y_bottom = 0.5 * bdia.max()
    y_top = y_bottom + p.prep.box_ratio * p.h
    solid = (1.0 - p.prep.fill_porosity) * length * p.h - half
    gdia, gx, gy = draped_rows(rng, length, y_bottom + 0.5 * bdia.max(), solid, g.d, g.size_std_over_d,
                               g.size_clip, y_top - 0.5 * tdia.max())
    cell_height = 2.0 * (y_top + tdia.max())
    return LayerLayout(length, (bdia, bx, np.full(bdia.size, y_bottom)), (tdia, tx, np.full(tdia.size, y_top)),
                       (gdia, gx, gy), cell_height)


LAYOUTS = {"compaction": layout_loose, "granfrix": layout_draped}


def layout(p):
    """Initial layer for parameters p (configs.params.Params), seeded by layer.seed: walls by layer.walls,
    gouge placement by prep.kind (:data:`LAYOUTS`)."""
    return LAYOUTS[p.prep.kind](p, np.random.default_rng(p.layer.seed))


def disk_area_below(yc, r, y):
    """Area [m2] of disks (centres yc, radii r; arrays) below the horizontal line(s) y (broadcast)."""
    u = np.clip((y - yc) / r, -1.0, 1.0)
    return r ** 2 * (u * np.sqrt(1.0 - u ** 2) + np.arcsin(u) + 0.5 * np.pi)
