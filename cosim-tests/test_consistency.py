"""One design in the FMU and in stagesim (issue 13): the packaged FMU, given the start values that
`stagesim simulate --json` lists for a scenario (`fmu_parameters`, the resolved design), runs the
same design as `stagesim simulate` and agrees with `stagesim mission` on the success probability
and the Delta-V capacity at t = 0, and with `simulate` on the staging sequence, Delta-V and escape.

Each scenario is given as `--set` overrides of the embedded default, the same way a user writes
them. Tolerances: t = 0 quantities are the same closed forms (1e-12 relative); the run is sampled at
the same 6 h communication step as `simulate`, so events agree to within one step.
"""

import json
import pathlib
import subprocess

import pytest
from fmpy import simulate_fmu

STEP_S = 6 * 3600.0
ROOT = pathlib.Path(__file__).resolve().parent.parent

CASES = {
    "default": [],
    "3u-target": ["--scenario", str(ROOT / "scenarios/3u-target.toml")],
    "1 stage": ["stages.count=1"],
    "12 kg 6U, Isp 3000 s": ["spacecraft.initial_mass_kg=12", "spacecraft.volume_u=6",
                             "thruster.specific_impulse_s=3000", "stages.count=auto"],
    "throttle 0.5": ["thruster.throttle=0.5", "stages.count=14"],
    "duty cycle 0.5": ["thruster.duty_cycle=0.5"],
    "fuel 0.05 kg": ["stages.fuel_mass_kg=0.05"],
    "3 stages": ["stages.count=3"],
    "orbit disabled": ["orbit.enabled=false"],
}


def stagesim(binary, sets, *args):
    """`stagesim <sets> --json <args>`; `sets` are `--set` overrides, or `--scenario FILE`."""
    cmd = [binary]
    rest = list(sets)
    while rest:
        s = rest.pop(0)
        cmd += [s, rest.pop(0)] if s == "--scenario" else ["--set", s]
    out = subprocess.run(cmd + ["--json", *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("name", list(CASES))
def test_fmu_runs_the_design_stagesim_reviews(fmu_path, stagesim_bin, name):
    sets = CASES[name]
    sim = stagesim(stagesim_bin, sets, "simulate", "--step-h", "6")
    mission = stagesim(stagesim_bin, sets, "mission")["mission"]
    start = dict(sim["fmu_parameters"])
    stop = sim["last"]["time_s"]
    res = simulate_fmu(fmu_path, start_values=start, stop_time=stop, output_interval=STEP_S,
                       output=["successProbability", "deltaVCapacity", "thrust", "deltaV",
                               "stagesEjected", "orbit.escaped", "mass"])

    # t = 0: the one success definition and the capacity, as mission and simulate give them.
    assert res["successProbability"][0] == pytest.approx(mission["success"]["probability"], rel=1e-12)
    assert res["successProbability"][0] == pytest.approx(sim["initial"]["success_probability"], rel=1e-12)
    assert res["deltaVCapacity"][0] == pytest.approx(mission["achieves"]["delta_v_capability_m_s"], rel=1e-12)
    assert res["thrust"][0] == pytest.approx(mission["average_thrust_n"], rel=1e-12)

    # The run: same staging, Delta-V and mass at the end as stagesim's time-domain run.
    assert int(res["stagesEjected"][-1]) == sim["last"]["stages_ejected"]
    assert res["deltaV"][-1] == pytest.approx(sim["last"]["delta_v_m_s"], rel=1e-9)
    assert res["mass"][-1] == pytest.approx(sim["last"]["mass_kg"], rel=1e-9)
    if sim["escape_time_s"] is not None:
        i = next(k for k, e in enumerate(res["orbit.escaped"]) if e)
        assert res["time"][i - 1] < sim["escape_time_s"] <= res["time"][i]


def test_series_string_is_refused_by_stagesim_and_the_fmu(fmu_path, stagesim_bin):
    """Two fuse wires in series cannot release a stage (the first melt opens the circuit): stagesim
    says so and the FMU, given the same design, refuses to initialize rather than pretend."""
    sets = ["staging.wire_topology=series"]
    fuse = stagesim(stagesim_bin, sets, "fuse")
    assert fuse["release"]["releases"] is False and "series" in fuse["release"]["why_not"]
    out = subprocess.run([stagesim_bin, "--set", sets[0], "simulate"], capture_output=True, text=True)
    assert out.returncode != 0 and "series" in out.stderr
    design = stagesim(stagesim_bin, sets, "scenario", "--check")["design"]
    assert design["release"]["wire_topology"] == "series"
    # The FMU's start values for the same design (taken from the default's list, topology changed).
    start = dict(stagesim(stagesim_bin, [], "simulate", "--max-days", "1")["fmu_parameters"])
    assert start["staging.wireTopology"] == 1  # thermal_fuse::Topology::ALL = [parallel, series]
    start["staging.wireTopology"] = 2
    with pytest.raises(Exception):
        simulate_fmu(fmu_path, start_values=start, stop_time=3600.0, output_interval=600.0)


def test_a_seeded_run_repeats_in_the_fmu(fmu_path, stagesim_bin):
    """`simulate --lifetime-seed 5` draws the stage lifetimes; its `fmu_parameters` carry the seed,
    so the FMU given them releases the stages at the same times (to within one step) and ends with
    the same Delta-V, not the mean-lifetime sequence."""
    sim = stagesim(stagesim_bin, [], "simulate", "--step-h", "6", "--lifetime-seed", "5")
    mean = stagesim(stagesim_bin, [], "simulate", "--step-h", "6")
    start = dict(sim["fmu_parameters"])
    assert start["stage.lifetimeSeed"] == 5
    assert sim["release_times_s"][0] != mean["release_times_s"][0]
    res = simulate_fmu(fmu_path, start_values=start, stop_time=sim["last"]["time_s"],
                       output_interval=STEP_S, output=["stagesEjected", "deltaV"])
    first = next(k for k, n in enumerate(res["stagesEjected"]) if n >= 1)
    assert res["time"][first - 1] < sim["release_times_s"][0] <= res["time"][first]
    assert res["deltaV"][-1] == pytest.approx(sim["last"]["delta_v_m_s"], rel=1e-9)
