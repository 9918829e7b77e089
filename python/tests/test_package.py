"""The stagesim Python package: it installs from its wheel into a fresh venv, every analysis
equals the command line's `--json` number for number (bit for bit: the same request, the same
code), errors carry the command's messages, and the report is the command's report."""

import json
import math
import pathlib
import subprocess
import sys
import venv

import numpy as np
import pytest

import stagesim

# (analysis, keyword options, the same as flags). Small Monte Carlo sizes keep each under a
# second or so; every analysis of `stagesim.ANALYSES` appears at least once.
CASES = [
    ("mission", {"mc_samples": 20_000, "no_fuel": True, "outage_days": 28}, ["--mc-samples", "20000", "--no-fuel", "--outage-days", "28"]),
    ("mission", {"delta_v": 900.0, "mc_samples": 5000}, ["--delta-v", "900", "--mc-samples", "5000"]),
    ("degrade", {"after_h": 100.0, "thrust_factor": 0.75, "samples": 4000, "mass_average": "with-fuel"},
     ["--after-h", "100", "--thrust-factor", "0.75", "--samples", "4000", "--mass-average", "with-fuel"]),
    ("degrade", {"after_h": 50.0, "thrust_factor": 0.6, "stages": 8, "samples": 2000, "fuel_model": "loaded"},
     ["--after-h", "50", "--thrust-factor", "0.6", "--stages", "8", "--samples", "2000", "--fuel-model", "loaded"]),
    ("fuse", {"skew_samples": 20, "esr_mohm": 120.0}, ["--skew-samples", "20", "--esr-mohm", "120"]),
    ("fuse", {"thesis_test": True, "model": "1d", "cells": 20}, ["--thesis-test", "--model", "1d", "--cells", "20"]),
    ("fuse", {"survey": True}, ["--survey"]),
    ("modes", {"boundary": "bus", "dry": True}, ["--boundary", "bus", "--dry"]),
    ("escape", {"staged": True, "law": "velocity"}, ["--staged", "--law", "velocity"]),
    ("escape", {"s_table": True}, ["--s-table"]),
    ("escape", {"guidance": "lqr", "lqr_model": "thesis"}, ["--guidance", "lqr", "--lqr-model", "thesis"]),
    ("eject", {"skew_ms": 1.5}, ["--skew-ms", "1.5"]),
    ("study", {"runs": 40, "seed": 7, "release": "sigma", "release_sigma_ms": 1.0},
     ["--runs", "40", "--seed", "7", "--release", "sigma", "--release-sigma-ms", "1"]),
    ("simulate", {"input": ["0:power.available=3"], "step_h": 12.0}, ["--input", "0:power.available=3", "--step-h", "12"]),
    ("nea", {"dry_mass_kg": 0.2}, ["--dry-mass-kg", "0.2"]),
    ("mjcf", {"modal": True, "wire_stiffness_n_per_m": 5e5}, ["--modal", "--wire-stiffness-n-per-m", "500000"]),
    ("design", {"quick": True, "particles": 4, "iterations": 2, "restarts": 1, "verify": 1},
     ["--quick", "--particles", "4", "--iterations", "2", "--restarts", "1", "--verify", "1"]),
]


def same(a, b, path="$"):
    """Equal JSON values; numbers bit for bit (NaN and infinity are written as null by both)."""
    assert type(a) is type(b) or (isinstance(a, (int, float)) and isinstance(b, (int, float))), f"{path}: {a!r} vs {b!r}"
    if isinstance(a, dict):
        assert list(a) == list(b), f"{path}: keys {list(a)} vs {list(b)}"
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), f"{path}: {len(a)} vs {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert float(a) == float(b) and math.copysign(1, a) == math.copysign(1, b), f"{path}: {a!r} vs {b!r}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def test_every_analysis_is_covered():
    assert {c[0] for c in CASES} == set(stagesim.ANALYSES)


@pytest.mark.parametrize("name,options,flags", CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
def test_each_analysis_equals_the_commands_json(cli, name, options, flags):
    ours = stagesim.analyse(name, None, raw=True, **options)
    theirs = cli(name, *flags)
    if name == "mission":
        # The command adds the figures it could not draw under --out (none without --out).
        assert theirs["figures_skipped"] == []
        theirs = theirs["mission"]
    same(ours, theirs)


def test_a_scenario_dict_is_a_partial_file(cli, tmp_path):
    partial = {"stages": {"count": 6}, "thruster": {"throttle": 0.8}}
    toml = tmp_path / "six.toml"
    toml.write_text("[stages]\ncount = 6\n[thruster]\nthrottle = 0.8\n")
    ours = stagesim.analyse("mission", partial, raw=True, mc_samples=5000)
    theirs = cli("--scenario", str(toml), "mission", "--mc-samples", "5000")["mission"]
    same(ours, theirs)
    assert ours["achieves"]["stages"] == 6
    # The same scenario three ways: the dict completed, the file, its text.
    full = stagesim.load_scenario(str(toml))
    assert full == stagesim.load_scenario(toml.read_text()) == stagesim.load_scenario(toml)
    assert full["stages"]["count"] == 6 and full["thruster"]["throttle"] == 0.8
    assert full["spacecraft"] == stagesim.default_scenario()["spacecraft"]
    same(stagesim.analyse("mission", full, raw=True, mc_samples=5000), ours)


def test_modes_psd_and_eject_mjcf_files_are_paths_as_on_the_command_line(cli, tmp_path):
    psd = tmp_path / "launch.psd"
    psd.write_text("# Hz g^2/Hz\n20 0.01\n80 0.04\n500 0.04\n2000 0.01\n")
    same(stagesim.analyse("modes", None, raw=True, psd=psd), cli("modes", "--psd", str(psd)))
    mjcf = tmp_path / "stack.xml"
    subprocess.run([cli.path, "mjcf", "--write", str(mjcf)], check=True, capture_output=True)
    same(
        stagesim.analyse("eject", None, raw=True, mjcf=str(mjcf), duration_s=1.0),
        cli("eject", "--mjcf", str(mjcf), "--duration-s", "1"),
    )


def test_results_come_with_numpy_arrays():
    sim = stagesim.analyse("simulate")
    assert sim["ending"] == "escape", sim["ending"]
    fuse = stagesim.analyse("fuse")
    traces = fuse["check"]["outcome"]["traces"]
    t = traces["time_s"]
    assert isinstance(t, np.ndarray) and t.dtype == np.float64 and t.ndim == 1 and len(t) > 10
    assert np.all(np.diff(t) > 0)
    # The capacitor discharges: its voltage never rises.
    assert np.all(np.diff(traces["capacitor_voltage_v"]) <= 1e-12)
    # A list of same-keyed numeric records becomes one array per key.
    st = stagesim.analyse("study", runs=40)
    runs = st["result"]["runs"]
    assert isinstance(runs, list)  # its records hold lists too: kept as records
    cols = stagesim.arrays([{"a": 1, "b": 2.5}, {"a": 3, "b": None}])
    assert cols["a"].tolist() == [1.0, 3.0] and cols["b"][0] == 2.5 and np.isnan(cols["b"][1])


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda: stagesim.analyse("simulate", step_h=-1.0), "--step-h = -1: must be a finite number > 0 h"),
        (lambda: stagesim.analyse("mission", delta_v=-5.0), "--delta-v = -5: must be a finite number > 0 m/s"),
        (lambda: stagesim.analyse("fuse", wires=20), "--wires = 20: must be from 1 to 16"),
        (lambda: stagesim.analyse("mission", bogus=1), "unknown field `bogus`, expected one of `delta_v`"),
        (lambda: stagesim.analyse("missions"), "no analysis `missions`: expected one of mission, degrade"),
        (lambda: stagesim.analyse("mission", {"stages": {"count": 0}}), "`stages.count` = 0: must be a whole number from 1 to 100"),
        (lambda: stagesim.analyse("mission", {"stage": {"count": 2}}), "stage"),
        (lambda: stagesim.load_scenario("missing.toml"), "reading the scenario file missing.toml"),
        (lambda: stagesim.load_scenario("scenarios/typo"), "reading the scenario file scenarios/typo"),
        (lambda: stagesim.analyse("mission", mc_samples=object()), "not representable as JSON"),
        (lambda: stagesim.analyse("escape", law="sideways"), "unknown variant `sideways`, expected `angular` or `velocity`"),
    ],
)
def test_errors_are_stagesim_errors_with_the_commands_messages(call, message):
    with pytest.raises(stagesim.StagesimError) as e:
        call()
    assert message in str(e.value), str(e.value)


def test_numpy_values_are_numbers_and_the_error_pickles():
    import pickle

    a = stagesim.analyse("mission", {"stages": {"count": np.int64(6)}}, raw=True, mc_samples=np.int64(5000))
    b = stagesim.analyse("mission", {"stages": {"count": 6}}, raw=True, mc_samples=5000)
    same(a, b)
    e = pickle.loads(pickle.dumps(stagesim.StagesimError("x")))
    assert isinstance(e, stagesim.StagesimError) and str(e) == "x"
    assert stagesim.StagesimError.__module__ == "stagesim._stagesim"
    # One record is a dict of one-element arrays, as many are.
    assert stagesim.arrays([{"a": 1.0}])["a"].tolist() == [1.0]
    assert stagesim.arrays([]) == []


def test_the_same_messages_as_the_command(cli):
    out = subprocess.run([cli.path, "simulate", "--step-h", "-1"], capture_output=True, text=True)
    with pytest.raises(stagesim.StagesimError) as e:
        stagesim.analyse("simulate", step_h=-1.0)
    assert str(e.value) in out.stderr, (str(e.value), out.stderr)


def test_report_writes_the_commands_report(tmp_path, cli):
    r = stagesim.report(None, tmp_path / "py", quick=True)
    assert (tmp_path / "py" / "index.html").is_file()
    assert r == json.loads((tmp_path / "py" / "report.json").read_text())
    subprocess.run([cli.path, "--out", str(tmp_path / "cli"), "report", "--quick"], check=True, capture_output=True)
    theirs = json.loads((tmp_path / "cli" / "report.json").read_text())
    # The verdicts and their values agree row for row (timings and dates differ).
    rows = lambda rep: [(c["id"], c["verdict"], c.get("value")) for c in rep["review"]["checks"]]
    assert rows(r) == rows(theirs)


def test_the_wheel_installs_into_a_fresh_venv(wheel, tmp_path):
    env = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env)
    py = env / "bin" / "python"
    # Its dependencies (numpy, mujoco) come from PyPI, or pip's cache.
    subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--disable-pip-version-check", str(wheel)], check=True)
    code = (
        "import json, stagesim; "
        "n = stagesim.analyse('nea'); "
        "e = stagesim.analyse('eject', duration_s=0.5, no_cross_check=True); "
        "print(json.dumps([n['rows'][0]['minimum']['stages'], e['ejections'][0]['stage'], stagesim.__file__]))"
    )
    out = subprocess.run([str(py), "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    stages, stage, where = json.loads(out.stdout)
    assert stages == stagesim.analyse("nea")["rows"][0]["minimum"]["stages"] and stage == 1
    assert pathlib.Path(where).is_relative_to(env), where
