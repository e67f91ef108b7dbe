"""Generated tables inside the docs (catalog/doc_blocks.py)."""
import pytest



def test_results_doc_tables_are_replaced_and_a_missing_one_named(monkeypatch):
    """catalog/doc_blocks.py swaps the cost line and each table by its header, prose untouched."""
    from catalog.doc_blocks import HEADERS, DocError, replace_tables
    doc = ["# Results", "cost: of another study", "cost: old", "prose before"]
    out = ["wrote x", "cost: 9 CPU-hours"]
    for k, head in enumerate(HEADERS):
        doc += [head + " old |", "|---|", "| old row |", "", "prose %d" % k]
        out += ["", head + " new |", "|---|", "| new row %d |" % k, "| another |"]
    new = replace_tables(doc, out)
    assert new[1:3] == ["cost: of another study", "cost: 9 CPU-hours"] and "prose before" in new and "prose 2" in new
    assert sum(line.startswith("| old") for line in new) == 0 and "| new row 1 |" in new
    assert new.count("| another |") == len(HEADERS)
    with pytest.raises(DocError, match="regime_map.py output"):
        replace_tables(doc, out[:2])
