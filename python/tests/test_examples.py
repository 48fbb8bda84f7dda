"""Runs the Python examples of docs/examples/python: table52.py and the notebook baxter_phi4.ipynb.

The notebook is executed with `jupyter nbconvert --execute` (Debian's jupyter-nbconvert and
python3-ipykernel); without nbconvert or a python3 kernel its code cells run as one script
instead, with a warning saying so.
"""
import ast
import os
import pathlib
import shutil
import subprocess
import sys
import warnings

import nbformat

import ltlmp

ROOT = pathlib.Path(os.environ.get("LTLMP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = ROOT / "docs" / "examples" / "python"
NOTEBOOK = EXAMPLES / "baxter_phi4.ipynb"
NOTEBOOK_TIMEOUT_S = 300


def _env():
    """The environment of the examples: this process's, with the ltlmp package it imported on
    PYTHONPATH (it reaches the notebook's kernel) and the repository root."""
    env = dict(os.environ)
    package_parent = str(pathlib.Path(ltlmp.__file__).resolve().parents[1])
    paths = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    if package_parent not in paths:
        paths.insert(0, package_parent)
    env["PYTHONPATH"] = os.pathsep.join(paths)
    env.setdefault("LTLMP_SOURCE_DIR", str(ROOT))
    env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # ipykernel's debugger warning
    env.setdefault("MPLBACKEND", "Agg")
    return env


def test_table52(tmp_path):
    out = tmp_path / "table52.svg"
    run = subprocess.run([sys.executable, str(EXAMPLES / "table52.py"), "--out", str(out)],
                         cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=300)
    print(run.stdout)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "| 5 | 6 | 27 / 27 |" in run.stdout
    assert out.is_file() and out.stat().st_size > 0


def _nbconvert():
    """The nbconvert command and the reason it cannot be used (one of them is None)."""
    if shutil.which("jupyter-nbconvert"):
        command = [shutil.which("jupyter-nbconvert")]
    elif shutil.which("jupyter") and subprocess.run([shutil.which("jupyter"), "nbconvert", "--version"],
                                                    capture_output=True).returncode == 0:
        command = [shutil.which("jupyter"), "nbconvert"]
    elif subprocess.run([sys.executable, "-m", "nbconvert", "--version"], capture_output=True).returncode == 0:
        command = [sys.executable, "-m", "nbconvert"]
    else:
        return None, "no jupyter-nbconvert, `jupyter nbconvert` or nbconvert module"
    try:
        from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel
    except ImportError:
        return None, "no jupyter_client module"
    try:
        argv = KernelSpecManager().get_kernel_spec("python3").argv
    except NoSuchKernel:
        return None, "no python3 kernel (Debian's python3-ipykernel)"
    if subprocess.run([argv[0], "-c", "import ipykernel, ltlmp"], env=_env(),
                      capture_output=True).returncode != 0:
        return None, f"the python3 kernel's interpreter {argv[0]} cannot import ipykernel and ltlmp"
    return command, None


def _notebook_as_script(nb):
    """The code cells as one script; the last cell's last expression is shown as Jupyter would:
    the script checks that its HTML is the replay's iframe."""
    cells = [ast.parse(c.source) for c in nb.cells if c.cell_type == "code"]
    last = cells[-1].body[-1]
    assert isinstance(last, ast.Expr), "the notebook's last cell should end in an expression"
    cells[-1].body[-1] = ast.Assign(targets=[ast.Name("_shown", ast.Store())], value=last.value, lineno=0)
    check = ("html = _shown._repr_html_()\n"
             "assert html and '<iframe' in html, html\n"
             "print('replay HTML:', len(html), 'characters')\n")
    return "\n".join(ast.unparse(ast.fix_missing_locations(c)) for c in cells) + "\n" + check


def _run_as_script(tmp_path):
    script = tmp_path / "baxter_phi4.py"
    script.write_text(_notebook_as_script(nbformat.read(NOTEBOOK, as_version=4)))
    return subprocess.run([sys.executable, str(script)], cwd=EXAMPLES, env=_env(),
                          capture_output=True, text=True, timeout=NOTEBOOK_TIMEOUT_S)


def test_notebook(tmp_path):
    command, why_not = _nbconvert()
    if command is None:
        message = f"baxter_phi4.ipynb: {why_not}; running its code cells as one script instead"
        print(message)
        warnings.warn(message)
        run = _run_as_script(tmp_path)
        print(run.stdout)
        assert run.returncode == 0, run.stdout + run.stderr
        return

    run = subprocess.run(command + ["--to", "notebook", "--execute",
                                    f"--ExecutePreprocessor.timeout={NOTEBOOK_TIMEOUT_S}",
                                    "--output", "executed", "--output-dir", str(tmp_path), str(NOTEBOOK)],
                         env=_env(), capture_output=True, text=True, timeout=NOTEBOOK_TIMEOUT_S + 60)
    assert run.returncode == 0, run.stdout + run.stderr
    executed = nbformat.read(tmp_path / "executed.ipynb", as_version=4)
    outputs = [o for c in executed.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    html = [o.data["text/html"] for o in outputs if "text/html" in o.get("data", {})]
    assert any("<iframe" in h for h in html), "no replay (text/html with an iframe) among the outputs"
    print("".join(o.text for o in outputs if o.output_type == "stream"))
