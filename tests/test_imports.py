"""The package's import graph (every import statement, in functions and under
TYPE_CHECKING too, read with ast): no cycles, and each layer imports only from itself and
the layers below it (docs/architecture.md)."""

import ast
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "agvsumo"
#: the layers, lowest first: a module may import from its own layer and those before it
LAYERS = [
    ("agvsumo.errors", "agvsumo.param", "agvsumo.files", "agvsumo.palette", "agvsumo.profiles"),
    ("agvsumo.layout", "agvsumo"),  # (the package's own __init__: the layout API)
    ("agvsumo.world", "agvsumo.comms"),
    ("agvsumo.controllers", "agvsumo.sumo"),
    ("agvsumo.fleet",),
    ("agvsumo.settings", "agvsumo.sim"),
    ("agvsumo.experiment", "agvsumo.viz", "agvsumo.vda5050"),
    ("agvsumo.cli", "agvsumo.__main__"),
]
#: pairs of one layer that must not import each other
APART = [("agvsumo.controllers", "agvsumo.sumo"), ("agvsumo.world", "agvsumo.comms")]


def _inside(module: str, name: str) -> bool:
    """``module`` is ``name`` or lies in it (the package's own ``agvsumo`` only itself)."""
    return module == name or (name != "agvsumo" and module.startswith(name + "."))


def layer_of(module: str) -> int:
    """The index in LAYERS of the layer naming ``module`` or its package."""
    found = [k for k, names in enumerate(LAYERS) for name in names if _inside(module, name)]
    assert len(found) == 1, (module, found)
    return found[0]


def _part(module: str, names: tuple[str, ...]) -> str | None:
    return next((n for n in names if _inside(module, n)), None)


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
    up = [(a, b) for a, b in graph.edges if layer_of(b) > layer_of(a)]
    assert up == []
    across = []
    for a, b in graph.edges:
        for pair in APART:
            pa, pb = _part(a, pair), _part(b, pair)
            if pa and pb and pa != pb:
                across.append((a, b))
    assert across == []


def test_every_module_is_in_a_layer():
    assert {m: layer_of(m) for m in modules()}  # layer_of asserts it finds one
    with pytest.raises(AssertionError):
        layer_of("agvsumo.no_such_layer")


def test_the_graph_sees_imports_in_functions_and_for_type_hints():
    graph = import_graph()
    assert graph.has_edge("agvsumo.controllers", "agvsumo.controllers.cnet")  # in registry()
    assert graph.has_edge("agvsumo.sim.outputs", "agvsumo.sim.loop")  # under TYPE_CHECKING
