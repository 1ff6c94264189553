"""The examples of docs/python.md run as written (in order, in one namespace, in a scratch folder)."""

import os
import pathlib
import re

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_every_python_example_of_the_docs_runs(tmp_path):
    text = (REPO / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 6
    namespace = {}
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        for i, block in enumerate(blocks):
            exec(compile(block, "docs/python.md example %d" % (i + 1), "exec"), namespace)
    finally:
        os.chdir(cwd)
