"""Grain sizes and the initial (loose) layout of a periodic 2D gouge layer between two rough walls.

Pure numpy, no YADE: the scene module turns these arrays into bodies. Lengths in metres.

Layout along y (cell periodic in x with length L, and in y with a gap so the walls never meet):
bottom wall row (centres on y = y_bottom), loose gouge lattice above it, top wall row above the lattice.
Wall grains touch their neighbours along their centre line, so no gouge grain can cross that line and
the layer between the two centre lines is well defined (see :func:`layer_porosity`).
"""
import math

import numpy as np

__all__ = ["truncated_gaussian_diameters", "wall_row", "gouge_count", "loose_lattice", "layer_porosity",
           "disk_area_below",
           "LayerLayout", "layout"]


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


def layout(p, target_porosity=0.185, jitter=0.2):
    """Generate the loose layer for parameters p (see configs.params.Params), seeded by layer.seed.

    target_porosity (paper Table 1: phi0 ~ 0.185) only sets how many grains fill h_over_d*d once dense;
    jitter is the free gap of the loose lattice as a fraction of d_max."""
    g = p.grains
    rng = np.random.default_rng(p.layer.seed)
    length = p.length
    bdia, bx = wall_row(rng, length, g.d, g.size_std_over_d, g.size_clip)
    tdia, tx = wall_row(rng, length, g.d, g.size_std_over_d, g.size_clip)
    y_bottom = 0.5 * p.d_max
    half = 0.5 * float(np.sum(np.pi * bdia ** 2 / 4) + np.sum(np.pi * tdia ** 2 / 4))
    n = gouge_count(length, p.h, g.d, g.size_std_over_d, g.size_clip, target_porosity, rng, half)
    gdia = truncated_gaussian_diameters(rng, n, g.d, g.size_std_over_d, g.size_clip)
    gx, gy, y_lattice_top = loose_lattice(rng, gdia, length, y_bottom + 0.5 * p.d_max, p.d_max, jitter)
    y_top = y_lattice_top + 0.5 * p.d_max + jitter * p.d_max
    # the cell is periodic in y too: leave at least one loose-layer height of empty space above the top wall
    cell_height = 2.0 * (y_top + p.d_max)
    return LayerLayout(length,
                       (bdia, bx, np.full(bdia.size, y_bottom)),
                       (tdia, tx, np.full(tdia.size, y_top)),
                       (gdia, gx, gy),
                       cell_height)


def disk_area_below(yc, r, y):
    """Area [m2] of disks (centres yc, radii r; arrays) below the horizontal line(s) y (broadcast)."""
    u = np.clip((y - yc) / r, -1.0, 1.0)
    return r ** 2 * (u * np.sqrt(1.0 - u ** 2) + np.arcsin(u) + 0.5 * np.pi)
