"""Shared fixtures: the command line, the data directory and a runner for its JSON output.

CTest passes GAITCONT_CLI (the built `gaitcont` binary) and GAITCONT_DATA_DIR; PYTHONPATH
points at the built module (tests/python/CMakeLists.txt).
"""

import json
import math
import os
import subprocess

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        pytest.exit(f"{name} is not set (run through ctest -R python)", returncode=2)
    return value


@pytest.fixture(scope="session")
def cli():
    return _env("GAITCONT_CLI")


@pytest.fixture(scope="session")
def data_dir():
    return _env("GAITCONT_DATA_DIR")


@pytest.fixture(scope="session")
def table1(data_dir):
    return os.path.join(data_dir, "params", "table1.yaml")


@pytest.fixture(scope="session")
def run_cli(cli, tmp_path_factory):
    """run_cli(subcommand, *args, outputs=("--json",)) -> (returncode, {flag: text})."""

    def run(*args, outputs=("--json",)):
        out_dir = tmp_path_factory.mktemp("cli")
        paths = {flag: str(out_dir / f"out{i}") for i, flag in enumerate(outputs)}
        cmd = [cli, *args]
        for flag, path in paths.items():
            cmd += [flag, path]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        texts = {}
        for flag, path in paths.items():
            if os.path.exists(path):
                with open(path, encoding="utf-8") as f:
                    texts[flag] = f.read()
        return proc.returncode, texts

    return run


def same(a, b):
    """Exact equality of numbers (None == None, NaN == None as the JSON's null)."""
    if b is None:
        return a is None or (isinstance(a, float) and math.isnan(a))
    if a is None:
        return False
    return a == b


def json_of(text):
    return json.loads(text)
