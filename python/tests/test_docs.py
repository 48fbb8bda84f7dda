"""The code blocks of docs/python.md's sections on Robot, Scenario.reach and
the DFA's SVG run as written (from the repository root), and every
`print(...)  # X` line prints X."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import ltlmp

from conftest import ROOT

DOC = ROOT / "docs" / "python.md"
SECTIONS = ["## Robots: `ltlmp.Robot`", "## Reachability: `Scenario.reach`", "## DFAs in notebooks"]


def blocks(heading):
    text = DOC.read_text()
    start = text.index(heading + "\n")
    end = text.find("\n## ", start + len(heading))
    section = text[start:end if end >= 0 else None]
    return re.findall(r"```python\n(.*?)```", section, re.S)


@pytest.mark.parametrize("heading", SECTIONS)
def test_doc_example_runs_and_prints_what_it_says(heading):
    code = blocks(heading)
    assert code, f"no python block under {heading}"
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(pathlib.Path(ltlmp.__file__).resolve().parents[1]),
                                         env.get("PYTHONPATH", "")])
    for block in code:
        expected = [line.split("  # ", 1)[1] for line in block.splitlines()
                    if line.startswith("print(") and "  # " in line]
        run = subprocess.run([sys.executable, "-c", block], cwd=ROOT, env=env, capture_output=True, text=True,
                             timeout=120)
        assert run.returncode == 0, run.stderr
        assert run.stdout.splitlines() == expected
