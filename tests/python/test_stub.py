"""The committed type stub is the one generated from the parameter registry
(python/generate_stub.py), and names every registry parameter as a keyword."""

import os
import subprocess
import sys

import bikeofc
from conftest import SOURCE


def test_the_committed_stub_is_generated_from_the_registry():
    generated = subprocess.run(
        [sys.executable, os.path.join(SOURCE, "python", "generate_stub.py")],
        capture_output=True, text=True, check=True,
    ).stdout
    with open(os.path.join(SOURCE, "python", "bikeofc", "__init__.pyi")) as committed:
        assert committed.read() == generated, (
            "python/bikeofc/__init__.pyi is stale: regenerate it with "
            "PYTHONPATH=build/python /usr/bin/python3 python/generate_stub.py > python/bikeofc/__init__.pyi"
        )
    for p in bikeofc.parameters():
        assert f"    {p['name']}: " in generated
    compile(generated, "__init__.pyi", "exec")  # valid Python syntax
