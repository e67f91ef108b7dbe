"""The project's floors read off its folders (README, "Where things are"): every import of a project module,
at any depth of a file (function-level imports too), points down the layers, no module imports itself round
a circle, engines/ holds only what touches YADE, and no test imports a driver."""
import ast
import os

from tests.conftest import ROOT

# bottom to top; a module may import its own folder and the folders below it
LAYERS = ("physics", "configs", "granfrix", "store", "analysis", "study", "reports", "engines")
DRIVERS = ("yade_scripts", "figures", "benchmarks", "bootstrap")   # the top: drivers import every layer, not
#                                                                     each other (bootstrap: their shared helper)
NO_YADE = ("figures",)                                             # draws from records: never boots YADE
FOLDERS = LAYERS + DRIVERS


def _sources():
    for folder in FOLDERS:
        path = os.path.join(ROOT, folder + (".py" if folder == "bootstrap" else ""))
        if path.endswith(".py"):
            yield folder, "bootstrap", path
            continue
        for name in sorted(os.listdir(path)):
            if name.endswith(".py"):
                yield folder, "%s.%s" % (folder, name[:-3]), os.path.join(path, name)


def _imports(path):
    """Project module names (top folder first) a file imports, at any depth."""
    out = set()
    for node in ast.walk(ast.parse(open(path).read())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + ["%s.%s" % (node.module, a.name) for a in node.names]
        else:
            continue
        out.update(n for n in names if n.split(".")[0] in FOLDERS)
    return out


def _graph():
    files = {mod: (folder, path) for folder, mod, path in _sources()}
    edges = {}
    for mod, (_, path) in files.items():
        edges[mod] = {".".join(n.split(".")[:2]) if n.split(".")[0] != "bootstrap" else "bootstrap"
                      for n in _imports(path)} & set(files) - {mod}
    return files, edges


def _rank(folder):
    return LAYERS.index(folder) if folder in LAYERS else len(LAYERS)


def test_every_import_points_down_the_layers():
    files, edges = _graph()
    up = []
    for mod, deps in edges.items():
        src = files[mod][0]
        for dep in deps:
            dst = files[dep][0]
            if dst == src:
                continue
            if _rank(dst) > _rank(src) or (src in DRIVERS and dst in DRIVERS and dst != "bootstrap") or \
                    (src in NO_YADE and dst == "engines"):
                up.append("%s -> %s" % (mod, dep))
    assert not up, "imports against the layers (%s): %s" % (" < ".join(LAYERS + ("drivers",)), up)


def test_no_module_imports_itself_round_a_circle():
    _, edges = _graph()
    state, circles = {}, []

    def visit(m, stack):
        state[m] = "open"
        for d in sorted(edges[m]):
            if state.get(d) == "open":
                circles.append(stack[stack.index(d):] + [d] if d in stack else [m, d])
            elif d not in state:
                visit(d, stack + [d])
        state[m] = "done"
    for m in sorted(edges):
        if m not in state:
            visit(m, [m])
    assert not circles, "import circles: %s" % [" -> ".join(c) for c in circles]


def test_engines_hold_only_what_touches_yade():
    files, edges = _graph()
    pure = [m for m, (folder, path) in files.items() if folder == "engines" and m != "engines.__init__"
            and m != "engines.yade_env" and "engines.yade_env" not in edges[m]
            and "yade" not in {n.split(".")[0] for n in _imports_any(path)}]
    assert not pure, "modules of engines/ that never touch YADE (they belong below it): %s" % pure


def _imports_any(path):
    out = set()
    for node in ast.walk(ast.parse(open(path).read())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
    return out


TESTED_DRIVERS = ("benchmarks.live_timing",)   # a benchmark that is its own library: its test imports it


def test_tests_import_library_modules_never_drivers():
    bad = []
    folder = os.path.join(ROOT, "tests")
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".py"):
            continue
        text = open(os.path.join(folder, name)).read()
        for driver in ("yade_scripts", "benchmarks"):
            if 'os.path.join(ROOT, "%s")' % driver in text and ("sys.path" in text or "syspath_prepend" in text):
                bad.append("%s puts %s/ on sys.path" % (name, driver))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] in ("yade_scripts", "benchmarks"):
                mods = [node.module] + ["%s.%s" % (node.module, a.name) for a in node.names]
                if not any(m in TESTED_DRIVERS for m in mods):
                    bad.append("%s imports %s" % (name, node.module))
    assert not bad, bad
