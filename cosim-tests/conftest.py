"""Shared fixtures of the co-simulation tests: the packaged FMU (`STAGESIM_FMU`, set by
`cargo xtask test`; otherwise target/fmu/StagedPropulsion.fmu) unpacked once per session."""

import os
import pathlib

import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def fmu_path():
    path = pathlib.Path(os.environ.get("STAGESIM_FMU", ROOT / "target/fmu/StagedPropulsion.fmu"))
    if not path.is_file():
        pytest.fail(f"packaged FMU {path} is missing: run `cargo xtask fmu` (or `cargo xtask test`)")
    return str(path)


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def stagesim_bin():
    """The `stagesim` binary (`STAGESIM_BIN`, set by `cargo xtask test`; otherwise the debug build)."""
    path = pathlib.Path(os.environ.get("STAGESIM_BIN", ROOT / "target/debug/stagesim"))
    if not path.is_file():
        pytest.fail(f"stagesim binary {path} is missing: run `cargo build -p stagesim` (or `cargo xtask test`)")
    return str(path)
