"""Docs that cannot rot silently: README.md and docs/*.md quote what the records say (generated blocks), every
command they give names a script and options that exist (parsed by the driver's own option parser, not run),
every relative link and image resolves, and the project is not a diary of working sittings."""
import pytest
import glob
import os
import re
import shlex
import subprocess
import sys


from tests.conftest import ROOT

PAGES = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CHANGELOG.md")] + sorted(
    glob.glob(os.path.join(ROOT, "docs", "*.md")))
DIARY = re.compile(r"\b[Ss]essions? \d|\b(?:this|next|last|previous|that|later|earlier|one) session\b")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
COMMAND = re.compile(r"^(?:/usr/bin/python3|python3|yade|yade-batch|make)\b")


def _text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


@pytest.mark.records
def test_generated_blocks_are_what_the_records_say_now():
    """Every block is what its generator writes now: a block whose code and inputs are unchanged since it was
    written (its key in docs/blocks.json, reports/cache.py) and whose text is what was written is taken as is; any
    other is generated again and compared."""
    from reports import cache
    from reports.blocks import fill
    from reports.pages import current, page_blocks
    keys, made, stale = cache.load(), {}, []
    for path in PAGES:
        lines = _text(path).split("\n")
        now = page_blocks(lines, path)
        if fill(lines, lambda b: made[b] if b in made else made.setdefault(b, current(b, now.get(b), keys)),
                path) != lines:
            stale.append(os.path.relpath(path, ROOT))
    assert not stale, "stale generated blocks in %s: /usr/bin/python3 yade_scripts/update_docs.py" % stale


def _tracked_text_files():
    out = subprocess.run(["git", "-C", ROOT, "ls-files"], capture_output=True, text=True).stdout.split()
    for rel in out + [os.path.relpath(p, ROOT) for p in PAGES]:
        if rel.startswith(("results/", "docs/img/", "docs/data/")) or rel.endswith((".png", ".pdf", ".npz", ".so")):
            continue
        path = os.path.join(ROOT, rel)
        if os.path.isfile(path):
            yield rel, path


def _project_texts():
    """(path relative to the repository, text) of every tracked text file but this test's own."""
    for rel, path in sorted(set(_tracked_text_files())):
        if rel == "tests/reports/test_docs.py":
            continue
        try:
            yield rel, _text(path)
        except UnicodeDecodeError:
            continue


def test_no_working_sitting_is_named_anywhere_in_the_project():
    """"session" stays only where it means a YADE, Python or SLURM session; notes on a piece of work go in its
    issue's closing note, history in git and CHANGELOG.md."""
    hits = ["%s:%d: %s" % (rel, text[:m.start()].count("\n") + 1, m.group(0))
            for rel, text in _project_texts() for m in DIARY.finditer(text)]
    assert not hits, hits[:20]


def test_the_project_stands_alone_no_path_outside_the_repository():
    """Facts are measured inside the project or cited (the paper by authors, title and DOI; a public repository
    by URL and commit), never a path outside the repository, which a clone does not have."""
    hits = ["%s: %s" % (rel, m.group(0)) for rel, text in _project_texts()
            for m in re.finditer(r"\.\./shared\b|/work/shared", text)]
    assert not hits, hits


def _slug(heading):
    """GitHub's anchor of a markdown heading: lower case, punctuation but - and _ dropped, spaces to -."""
    h = heading.strip().lower()
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def _anchors(path):
    return {_slug(line.lstrip("#")) for line in _text(path).split("\n") if line.startswith("#")}


def test_every_relative_link_and_image_resolves():
    bad = []
    for page in PAGES:
        for target in LINK.findall(_text(page)):
            if re.match(r"^[a-z]+:", target):          # http(s), mailto: outside the project
                continue
            rel, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(page), rel)) if rel else page
            if not os.path.exists(dest):
                bad.append("%s: %s (no such file)" % (os.path.relpath(page, ROOT), target))
            elif anchor and dest.endswith(".md") and anchor not in _anchors(dest):
                bad.append("%s: %s (no such heading)" % (os.path.relpath(page, ROOT), target))
    assert not bad, bad


def _commands():
    """(page, command words) of every command the pages give: indented or fenced code lines and inline code
    spans that start with /usr/bin/python3, yade, yade-batch or make; placeholders (<...>, [...]) left out."""
    for page in PAGES:
        text = _text(page)
        spans = re.findall(r"`([^`\n]+)`", text)
        block = [line.strip() for line in text.split("\n") if line.startswith("    ")]
        for cmd in spans + block:
            cmd = cmd.split("#", 1)[0].strip().rstrip("\\").strip()
            if not COMMAND.match(cmd) or "&&" in cmd or "|" in cmd:
                continue
            cmd = re.sub(r"^OMP_NUM_THREADS=\d+ ", "", cmd)
            try:
                words = shlex.split(cmd)
            except ValueError:
                continue
            for stop in (">", ">>", "2>&1", ";"):          # the command ends where the shell takes over
                if stop in words:
                    words = words[:words.index(stop)]
            yield os.path.relpath(page, ROOT), [w for w in words if not re.search(r"[<>\[\]]|\.\.\.", w)]


def _makefile_targets():
    return set(re.findall(r"^([\w-]+):", _text(os.path.join(ROOT, "Makefile")), re.M))


def _script(words):
    """The repository script a command runs, and its arguments (None for make and yade-batch)."""
    if words[0] in ("/usr/bin/python3", "python3"):
        rest = [w for w in words[1:] if w != "-m"]
        return (rest[0], rest[1:]) if rest else (None, [])
    if words[0] == "yade":
        rest = [w for w in words[1:] if not w.startswith("-")]
        return (rest[0], rest[1:]) if rest else (None, [])
    return None, []


def test_every_command_in_the_docs_names_a_script_and_options_that_exist():
    bad, checked = [], 0
    targets = _makefile_targets()
    env = dict(os.environ, GOUGE_PARSE_ONLY="1", OMP_NUM_THREADS="1")
    seen = set()
    for page, words in _commands():
        key = tuple(words)
        if not words or key in seen:
            continue
        seen.add(key)
        if words[0] == "make":
            for target in (w for w in words[1:] if "=" not in w):
                if target not in targets:
                    bad.append("%s: make %s: no such target" % (page, target))
            continue
        if words[0] == "yade-batch":
            for w in words[1:]:
                if w.endswith((".table", ".py")) and not glob.glob(os.path.join(ROOT, w)):
                    bad.append("%s: %s: no such file" % (page, w))
            continue
        script, args = _script(words)
        if script is None or script in ("-m", "pytest") or not script.endswith(".py"):
            continue
        if not os.path.isfile(os.path.join(ROOT, script)):
            bad.append("%s: %s: no such script" % (page, script))
            continue
        args = [a for a in args if not a.startswith(("runs/", "packings/")) and "*" not in a]
        try:
            out = subprocess.run([sys.executable, script] + args, cwd=ROOT, env=env, capture_output=True, text=True,
                                 timeout=60)
        except subprocess.TimeoutExpired:
            bad.append("%s: %s: runs instead of parsing (its driver ignores $GOUGE_PARSE_ONLY)" % (page, script))
            continue
        checked += 1
        if out.returncode != 0 or "parses" not in out.stdout:
            bad.append("%s: %s: %s" % (page, " ".join(words), (out.stderr or out.stdout).strip().splitlines()[-1:]))
    assert checked > 10 and not bad, bad


def test_every_table_has_a_header_row_above_its_separator():
    """A markdown table renders only with a header row: a separator row (|---|) right after a line that is not
    a table row is a table whose header was lost."""
    lost = []
    for path in PAGES:
        lines = _text(path).split("\n")
        for i, line in enumerate(lines):
            if re.match(r"^\|(?:\s*:?-+:?\s*\|)+\s*$", line) and (i == 0 or not lines[i - 1].startswith("|")):
                lost.append("%s:%d" % (os.path.relpath(path, ROOT), i + 1))
    assert not lost, "tables without a header row: %s" % lost
