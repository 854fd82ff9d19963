"""The interpreter the module was built for: the build tree's launcher runs it whatever `python3` is first on PATH,
and an import from another interpreter fails with one line naming the one to use."""

import os
import subprocess
import sys

import pytest

import robosandbox as rs
from robosandbox import _build

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(rs.__file__)))  # build/python
HERE = os.path.dirname(os.path.abspath(__file__))


def launcher():
    if not os.path.exists(_build.LAUNCHER):
        pytest.skip("no launcher: the package is not in a build tree")
    return _build.LAUNCHER


def test_the_launcher_imports_the_module_with_another_python3_first_on_path(tmp_path):
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "python3").write_text("#!/bin/sh\necho 'not this one' >&2\nexit 3\n")
    (fake / "python3").chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PATH"] = f"{fake}:{env.get('PATH', '/usr/bin:/bin')}"
    # the README's Python line
    proc = subprocess.run([launcher(), "-c", "import robosandbox as rs; print(rs.toy_arm().dof, rs.__file__)"],
                          capture_output=True, text=True, env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    dof, path = proc.stdout.split()
    assert dof == "3" and path.startswith(PACKAGE_DIR)
    # and as the README shows it, on an example
    example = os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples", "homework_problem3.py")
    proc = subprocess.run([launcher(), example, str(tmp_path / "out")], capture_output=True, text=True, env=env,
                          cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr


def test_an_import_from_another_interpreter_names_the_one_the_module_was_built_for(tmp_path):
    # a venv of the build's own interpreter, without its site packages, is another interpreter without numpy
    venv = tmp_path / "venv"
    made = subprocess.run([_build.PYTHON, "-m", "venv", "--without-pip", str(venv)], capture_output=True, text=True)
    if made.returncode != 0:
        pytest.skip(f"cannot make a venv here: {made.stderr.strip()[:200]}")
    env = dict(os.environ, PYTHONPATH=PACKAGE_DIR)
    proc = subprocess.run([str(venv / "bin" / "python"), "-c", "import robosandbox"], capture_output=True, text=True,
                          env=env, cwd=tmp_path)
    assert proc.returncode == 1
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: robosandbox was built for " + _build.PYTHON), proc.stderr
    assert str(venv / "bin" / "python") in last and "No module named 'numpy'" in last


def test_the_build_records_this_interpreter():
    assert os.path.realpath(_build.PYTHON) == os.path.realpath(sys.executable)
    assert _build.explain_import_error(ImportError("x")) is None
