"""Which contact mechanism damps the layer's stress wave (docs/results.md, "What damps the wave"): one cyclic
run as run.py makes it, with the contact dashpot and/or sliding at contacts switched off once the scene is
built (after its start from rest, before the first cycle), then the damped column (analysis/momentum.py
``column_over_window``: phase speed c, quality factor Q) fitted to its sigma'_yy profiles over windows of
cycles. The run file goes to runs/probes/ under a name that says what was switched off: never a study's run,
so no figure reads it.

Usage (config words as for run.py; the command of docs/results.md's table):
    yade -n -x yade_scripts/loss_probe.py configs/dry_cyclic.toml configs/prep/granfrix.toml preset=paper \\
        forcing.frequency=10000 forcing.cycles=100 ... dashpot=0 sliding=1 [windows=2,10,30,60,100]
``dashpot=0``: the normal dashpot of every contact, present and future, is removed (cn = 0; cs is 0
already). ``sliding=0``: the Coulomb cap of every contact is raised to NO_SLIDING_MU fn, which no contact
reaches (the run records the largest |ft|/fn), so contacts stick (elastic tangential springs only). A complete probe is not run again: its fit is
printed from the file.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, OptionError, flag, integers, parse_options  # noqa: E402

OPTIONS = (Option("dashpot", flag, True, "keep the contacts' normal dashpot (0: cn = 0)"),
           Option("sliding", flag, True, "keep Coulomb sliding at contacts (0: cap raised to NO_SLIDING_MU fn)"),
           Option("windows", integers, [2, 10, 30, 60, 100], "cycle edges of the fit windows"))
NO_SLIDING_MU = 1e3    # tangential cap / fn, far above mu_g = 0.5 (Table 1): the run records the largest
#                        |ft|/fn its contacts reach (probe_max_ft_over_fn), which must stay below it


def switch_off(dashpot, sliding):
    """The session hook: remove the dashpot and/or sliding from the materials and every existing contact."""
    from engines.scene import set_friction
    from engines.yade_env import O

    def prepare(session):
        if not dashpot:
            for m in O.materials:
                m.cn = 0.0
            for i in O.interactions:
                if i.isReal:
                    i.phys.cn = 0.0
        if not sliding:
            set_friction(NO_SLIDING_MU)
    return prepare


def contacts_at_end(dashpot, sliding):
    """The probe's provenance: what was switched off, and over the contacts at the run's end (new ones
    included: the materials carry the change) the largest cn [N s/m], the smallest friction coefficient and
    the largest |ft|/fn (how near a contact came to its cap)."""
    from engines.yade_env import O
    real = [i.phys for i in O.interactions if i.isReal]
    ratios = [ph.shearForce.norm() / ph.normalForce.norm() for ph in real if ph.normalForce.norm() > 0]
    return dict(probe_dashpot=int(dashpot), probe_sliding=int(sliding), probe_contacts=len(real),
                probe_max_cn=max((ph.cn for ph in real), default=0.0),
                probe_min_friction=min((ph.tangensOfFrictionAngle for ph in real), default=0.0),
                probe_max_ft_over_fn=max(ratios, default=0.0))


def fit_table(path, edges):
    """Markdown rows of the damped column over the windows between consecutive cycle edges."""
    import numpy as np
    from analysis.momentum import column_over_window
    from store.runfile import read_run
    attrs, series, prof = read_run(path)
    T, ramp = attrs["period"], attrs["ramp_time"]
    last = (series["t"][-1] - ramp) / T
    rows = []
    for c0, c1 in zip(edges[:-1], edges[1:]):
        if c0 >= last:
            break
        fit = column_over_window(attrs, prof, ramp + c0 * T, ramp + min(c1, last) * T)
        if np.isfinite(fit["Q"]):
            rows.append("| %s | %g-%.0f | %d | %.3f | %.0f | %.2f | %.3f |" % (
                os.path.basename(path)[:-3], c0, min(c1, last), fit["profiles"], fit["ratio"], fit["c"], fit["Q"],
                fit["misfit"]))
    vmax = float(np.max(np.abs(series["vx_top"]))) / attrs["vstar"]
    return rows, vmax


def main(argv):
    try:
        o = parse_options(argv, OPTIONS, "loss_probe.py", passthrough=True)
    except OptionError as e:
        return str(e)
    from configs.cli import resolve
    from configs.params import ConfigError
    from store.naming import run_name
    try:
        p, _ = resolve(o.rest, ROOT, environ={})
        name = "%s_dashpot%d_sliding%d" % (run_name(p), o.dashpot, o.sliding)
        p, _ = resolve(o.rest + ["output.dir=" + os.path.join(p.output.dir, "probes"), "output.name=" + name],
                       ROOT, environ={})
    except ConfigError as e:
        return "config error: %s" % e
    from engines import runner
    path = runner.run_path(p, ROOT)
    try:
        s = runner.run_session(p, ROOT, prepare=switch_off(o.dashpot, o.sliding))
        s.runfile.set_attrs(**contacts_at_end(o.dashpot, o.sliding))
    except runner.RunComplete:
        print("probe %s is complete: its fit" % path)
    rows, vmax = fit_table(path, o.windows)
    print("| probe | cycles | profiles | bottom / top | c [m/s] | Q | misfit |\n|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print("max |V_top| = %.3g V*" % vmax)
    return 0


status = main(sys.argv[1:])
if isinstance(status, str):
    print(status, file=sys.stderr)
    sys.exit(2)
sys.exit(0)
