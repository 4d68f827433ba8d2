"""The committed type stubs (python/meshq/_meshq.pyi) are what python/tools/generate_stubs.py makes
from the module's quantity table, and they name every attribute the module has."""

import ast
import pathlib
import sys

import meshq

PYTHON_DIR = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PYTHON_DIR / "tools"))
import generate_stubs  # noqa: E402


def test_committed_stubs_are_current():
    committed = (PYTHON_DIR / "meshq" / "_meshq.pyi").read_text(encoding="utf-8")
    assert committed == generate_stubs.stubs(meshq.quantity_table(), meshq.immediate_table()), (
        "python/meshq/_meshq.pyi is stale: run PYTHONPATH=build/python /usr/bin/python3 "
        "python/tools/generate_stubs.py python/meshq/_meshq.pyi")


def test_stubs_list_every_public_attribute_of_the_classes():
    tree = ast.parse((PYTHON_DIR / "meshq" / "_meshq.pyi").read_text(encoding="utf-8"))
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    for name in ["Mesh", "IntrinsicGeometry", "VertexPositionGeometry", "EdgeLengthGeometry"]:
        stubbed = set()
        for node in classes[name].body:
            if isinstance(node, ast.AnnAssign):
                stubbed.add(node.target.id)
            elif isinstance(node, ast.FunctionDef):
                stubbed.add(node.name)
        cls = getattr(meshq, name)
        own = {a for a in vars(cls) if not a.startswith("_")}
        assert own <= stubbed, (name, sorted(own - stubbed))
