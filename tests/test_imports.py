"""The package's import graph (every import statement, in functions and under
TYPE_CHECKING too, read with ast): no cycles, and the controllers, the layout model and
the channel never reach for the fleet, SUMO or a run."""

import ast
from pathlib import Path

import networkx as nx

PACKAGE = Path(__file__).resolve().parent.parent / "agvsumo"
#: layer -> modules it must not import (by prefix)
FORBIDDEN = {
    "agvsumo.controllers": ("agvsumo.fleet", "agvsumo.sumo", "agvsumo.sim", "agvsumo.gui"),
    "agvsumo.layout": ("agvsumo.fleet", "agvsumo.sumo", "agvsumo.sim", "agvsumo.controllers"),
    "agvsumo.comms": ("agvsumo.fleet", "agvsumo.sumo", "agvsumo.sim", "agvsumo.controllers"),
    "agvsumo.param": ("agvsumo.",),
}


def modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        name = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        out[name.removesuffix(".__init__")] = path
    return out


def import_graph() -> nx.DiGraph:
    mods, graph = modules(), nx.DiGraph()
    for name, path in mods.items():
        graph.add_node(name)
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join([*parts, *([base] if base else [])])
                targets = [base, *(f"{base}.{a.name}" for a in node.names)]
            else:
                continue
            graph.add_edges_from((name, t) for t in targets if t in mods and t != name)
    return graph


def test_no_module_imports_itself_round_a_cycle():
    cycles = [sorted(c) for c in nx.strongly_connected_components(import_graph()) if len(c) > 1]
    assert cycles == []


def test_the_layers_import_nothing_above_them():
    graph = import_graph()
    wrong = [(a, b) for a, b in graph.edges
             for layer, banned in FORBIDDEN.items()
             if (a == layer or a.startswith(layer + ".")) and b.startswith(banned)]  # fmt: skip
    assert wrong == []


def test_the_graph_sees_imports_in_functions_and_for_type_hints():
    graph = import_graph()
    assert graph.has_edge("agvsumo.controllers", "agvsumo.controllers.cnet")  # in registry()
    assert graph.has_edge("agvsumo.outputs", "agvsumo.sim")  # under TYPE_CHECKING
