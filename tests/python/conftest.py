"""Shared fixtures of the Python package's tests: the CLI beside the module, the project's assets and scenes."""

import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture
def cli():
    """Runs the robosandbox command line (ROBOSANDBOX_CLI, set by CTest) and returns its CompletedProcess."""
    exe = os.environ.get("ROBOSANDBOX_CLI")
    if not exe:
        pytest.skip("ROBOSANDBOX_CLI is not set (run through ctest)")

    def run(*args, cwd=None):
        return subprocess.run([exe, *args], capture_output=True, text=True, cwd=cwd)

    return run


@pytest.fixture
def asset():
    return lambda name: os.path.join(ROOT, "assets", name)


@pytest.fixture
def scene_file():
    return lambda name: os.path.join(ROOT, "scenes", "examples", name)
