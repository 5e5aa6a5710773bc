"""docs/python.md's worked example, run: its ```python blocks in order, in one
namespace, in a scratch folder. Each block's comment-only lines ("# ...") are
what its print calls must write, so the figures in the document stay true."""

import contextlib
import io
import os
import pathlib
import re

from conftest import need

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def blocks():
    return re.findall(r"^```python\n(.*?)^```", DOC.read_text(), flags=re.S | re.M)


def test_doc_has_the_example():
    code = "\n".join(blocks())
    for call in ("pourpack.generate(", "pourpack.analyze(", "savefig(", "nx.Graph(", "degree_histogram(", ".save("):
        assert call in code, call


def test_worked_example_runs_and_prints_what_it_says(tmp_path, monkeypatch):
    for module in ("scipy", "matplotlib", "networkx"):
        need(module)
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for k, code in enumerate(blocks()):
        expected = [line[2:] for line in code.splitlines() if line.startswith("# ")]
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, f"{DOC.name} block {k + 1}", "exec"), namespace)
        assert out.getvalue().splitlines() == expected, f"block {k + 1}:\n{code}"
    for picture in ("packing.png", "degrees.png"):
        data = (tmp_path / picture).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000, picture
    assert sorted(os.listdir(tmp_path / "packing"))[0] == "connectivity.txt"


def test_readme_python_example_runs(tmp_path, monkeypatch):
    readme = DOC.parents[1] / "README.md"
    section = readme.read_text().split("\n## Python\n", 1)[1]
    code = re.search(r"^```python\n(.*?)^```", section, flags=re.S | re.M).group(1)
    monkeypatch.chdir(tmp_path)
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(code, "README.md, Python", "exec"), {})
    assert (tmp_path / "out" / "summary.json").exists()
