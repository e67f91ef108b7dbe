"""Generated blocks inside the docs (reports/blocks.py): found by their markers, refilled, prose untouched."""
import pytest

from reports.blocks import END, DocError, blocks, fill


def test_a_block_is_refilled_between_its_markers_and_the_prose_stays():
    page = ["# T", "prose", "<!-- generated: a:x -->", "old 1", "old 2", END, "more prose",
            "<!-- generated: b:y -->", END, "end"]
    assert [b[0] for b in blocks(page)] == ["a:x", "b:y"]
    new = fill(page, {"a:x": ["new"], "b:y": ["one", "two"]}.__getitem__)
    assert new == ["# T", "prose", "<!-- generated: a:x -->", "new", END, "more prose",
                   "<!-- generated: b:y -->", "one", "two", END, "end"]
    assert fill(new, {"a:x": ["new"], "b:y": ["one", "two"]}.__getitem__) == new      # idempotent


@pytest.mark.parametrize("page, match", [
    (["<!-- generated: a -->", "x"], "no end marker"),
    (["x", END], "without its block"),
    (["<!-- generated: a -->", "<!-- generated: b -->", END], "opens inside"),
])
def test_a_broken_block_is_named(page, match):
    with pytest.raises(DocError, match=match):
        blocks(page, "page.md")


def test_an_unknown_block_is_named_with_its_page():
    with pytest.raises(DocError, match="page.md: unknown generated block 'zz'"):
        fill(["<!-- generated: zz -->", END], {}.__getitem__, "page.md")
