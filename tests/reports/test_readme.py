"""README's verdicts (reports/readme.py) come from declared rules on the evidence: changing one draw's outcome in a
copy of the evidence changes the verdict its rule gives, and every rule reaches each of its verdicts."""
import copy

from reports import readme


def cell(k, n):
    return readme.wilson_cell(k, n)


def evidence():
    """Evidence of a study whose layer fails as the paper says (every claim reproduced)."""
    both = dict(criterion=[cell(9, 10), cell(9, 10)], magnitude=[cell(9, 10), cell(9, 10)])
    return dict(fail=copy.deepcopy(both), mode1=copy.deepcopy(both), mode2=copy.deepcopy(both),
                window=[cell(10, 10)] * 3, kilo_dry=cell(9, 10), kilo_wet=cell(8, 10), high_dry=cell(9, 10),
                high_wet=cell(9, 10), high_more=cell(9, 10), thr_dry=(0.70, 0.05, 8), thr_wet=(0.69, 0.05, 8),
                delay_1=(0.2, 0.1), delay_100=(0.3, 0.1), phi0=(0.185, 0.001, 8),
                gain_criterion=[0.0035] * 5, gain_magnitude=[0.0035] * 5, tau0_low=cell(0, 10), tau0_high=cell(9, 10),
                inertia_1=0.05, inertia_1k=0.8)


def verdicts(ev):
    return [line.split(" | ")[-1].split(" ([why]")[0] for line in readme.rows(ev)[2:]]


def test_a_study_like_the_papers_reproduces_every_claim():
    assert all(v.replace("criterion: ", "").replace("magnitude: ", "").split("; ") == ["reproduced"] * len(v.split("; "))
               for v in verdicts(evidence()))


def test_changing_one_records_outcome_changes_its_verdict():
    ev = evidence()
    ev["mode1"]["magnitude"][0] = cell(0, 10)          # dry Mode I draws that are micro-slips by magnitude
    v = verdicts(ev)[1]
    assert v == "criterion: reproduced; magnitude: partly"
    ev["mode1"]["magnitude"][1] = cell(0, 10)
    assert verdicts(ev)[1] == "criterion: reproduced; magnitude: not reproduced"
    ev["delay_1"] = (0.02, 0.15)                        # the 1 Hz delay's interval spans zero
    assert verdicts(ev)[6] == "partly"
    ev["delay_100"] = (0.0, 0.1)
    assert verdicts(ev)[6] == "not reproduced"


def test_each_rule_reaches_each_verdict():
    p = readme.RULES["probability"]
    assert (p([cell(9, 10)]), p([cell(0, 10)]), p([cell(5, 10)]), p([])) == \
        ("reproduced", "not reproduced", "partly", "not measured")
    r = readme.RULES["ratchet"]
    assert (r([0.0035]), r([0.0008]), r([-0.001]), r([])) == ("reproduced", "partly", "not reproduced", "not reproduced")
    ev = evidence()
    e = readme.RULES["equivalence"]
    assert e(ev) == "reproduced"
    assert e(dict(ev, thr_wet=(0.55, 0.01, 8))) == "partly"
    assert e(dict(ev, thr_wet=(0.55, 0.01, 8), kilo_wet=cell(0, 10))) == "not reproduced"
    t = readme.RULES["tau0"]
    assert (t(ev), t(dict(ev, tau0_high=cell(0, 10))), t(dict(ev, tau0_low=cell(9, 10)))) == \
        ("reproduced", "partly", "not reproduced")
    i = readme.RULES["inertia"]
    assert (i(ev), i(dict(ev, inertia_1k=0.1)), i(dict(ev, inertia_1=None))) == ("reproduced", "partly", "not measured")
