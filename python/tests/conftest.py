"""Fixtures of the Python package's tests: the `stagesim` binary the results are compared with
(`STAGESIM_BIN`, set by `cargo xtask test`; otherwise the debug build) and the wheel
(`STAGESIM_WHEEL`; otherwise the one in target/wheels)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """`cli(*args)`: the command's `--json` output, parsed."""
    path = pathlib.Path(os.environ.get("STAGESIM_BIN", ROOT / "target/debug/stagesim"))
    if not path.is_file():
        pytest.fail(f"stagesim binary {path} is missing: run `cargo build -p stagesim` (or `cargo xtask test`)")

    def run(*args):
        out = subprocess.run([str(path), "--json", *args], capture_output=True, text=True)
        if out.returncode != 0:
            raise AssertionError(f"stagesim {' '.join(args)} failed: {out.stderr}")
        return json.loads(out.stdout)

    run.path = str(path)
    return run


@pytest.fixture(scope="session")
def wheel():
    env = os.environ.get("STAGESIM_WHEEL")
    if env:
        return pathlib.Path(env)
    found = sorted((ROOT / "target/wheels").glob("stagesim-*.whl"))
    if not found:
        pytest.fail("no stagesim wheel in target/wheels: run `cargo xtask wheel --dev` (or `cargo xtask test`)")
    return found[-1]
