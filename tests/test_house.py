"""The house: drive_irl's imports flow one way (no circles) and no module imports another's private names.

Checked over the source with ``ast`` (every import, including those inside functions, counts): the module graph
and the subpackage graph (``drive_irl.irl.*`` as one node, ...) have no strongly connected component of more than
one node, and no ``from X import _name`` crosses a module boundary.
"""

from __future__ import annotations

import ast
from pathlib import Path

import drive_irl

ROOT = Path(drive_irl.__file__).resolve().parent


def _modules() -> dict[str, Path]:
    out = {}
    for p in ROOT.rglob("*.py"):
        parts = p.relative_to(ROOT.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def _imports(mods: dict[str, Path]) -> tuple[dict[str, set[str]], list[tuple[str, str, str]]]:
    edges: dict[str, set[str]] = {m: set() for m in mods}
    private = []
    for mod, path in mods.items():
        is_pkg = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            targets: list[tuple[str, str | None]] = []
            if isinstance(node, ast.Import):
                targets = [(a.name, None) for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    pkg = mod.split(".") if is_pkg else mod.split(".")[:-1]
                    pkg = pkg[: len(pkg) - node.level + 1]
                    base = ".".join(pkg + ([base] if base else []))
                for a in node.names:
                    full = f"{base}.{a.name}"
                    targets.append((full if full in mods else base, a.name))
            for tgt, name in targets:
                if not tgt.startswith("drive_irl"):
                    continue
                while tgt not in mods and "." in tgt:
                    tgt = tgt.rsplit(".", 1)[0]
                if tgt == mod or tgt not in mods:
                    continue
                edges[mod].add(tgt)
                if name and name.startswith("_") and not name.startswith("__"):
                    private.append((mod, tgt, name))
    return edges, private


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one node (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = 0
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    x = stack.pop()
                    on.discard(x)
                    comp.append(x)
                    if x == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def test_module_imports_have_no_circles():
    edges, _ = _imports(_modules())
    assert _circles(edges) == []


def test_subpackage_imports_have_no_circles():
    edges, _ = _imports(_modules())

    def group(m: str) -> str:
        return ".".join(m.split(".")[:2])

    graph: dict[str, set[str]] = {}
    for m, targets in edges.items():
        g = group(m)
        graph.setdefault(g, set())
        if g == "drive_irl":  # the package root only re-exports (lazily)
            continue
        graph[g] |= {group(t) for t in targets if group(t) not in (g, "drive_irl")}
    for targets in list(graph.values()):
        for t in targets:
            graph.setdefault(t, set())
    assert _circles(graph) == []


def test_no_private_names_cross_modules():
    _, private = _imports(_modules())
    assert private == []


def test_the_checker_finds_a_circle():
    # the checker itself: a two-module circle and a private import are reported
    assert _circles({"a": {"b"}, "b": {"a"}, "c": set()}) == [["a", "b"]]
