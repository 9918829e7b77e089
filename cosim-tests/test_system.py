"""The FMU as a component of a spacecraft simulation (issue 23): the design packaged by
`stagesim ssp`, run in libcosim as the master with a companion power-source FMU (a test fixture
built from fixtures/power_source.py with pythonfmu), and the same system in a small Python master
loop over fmpy.

The power source is a solar array behind a cylindrical Earth shadow (Sun fixed along theta = 0),
fed with the propulsion FMU's orbit.r and orbit.theta; its power.available goes to the
propulsion's power.available. At GEO the shadow covers asin(R_E / r) / pi = 4.8 % of the orbit.

Expected escape with eclipses (derivation): with an array of 10 W against the thrusters' 6.8 W,
power limits nothing in sunlight and stops everything in the shadow (the thrusters and the
charger; the fuse pulse draws no bus power). The stack's timeline in powered time is then the
standalone run's, and wall-clock time advances by dt = d(tau) / (1 - f(r)) with f(r) the shadow
fraction of the orbit at radius r (the spiral turns many times, near-circular, so the shadow
arc averages out; thrust off on one side of an orbit changes its eccentricity little over a
revolution). So t_escape = integral over the standalone run of dt / (1 - f(r(t))), and the
escape comes later by integral of f / (1 - f) dt: the test computes both from the standalone
run sampled at the communication step.
"""

import math
import os
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

libcosim = pytest.importorskip("libcosimpy", reason="libcosimpy is installed by cargo xtask setup")
pytest.importorskip("pythonfmu", reason="pythonfmu is installed by cargo xtask setup")
from libcosimpy.CosimEnums import CosimVariableType  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NS = 1_000_000_000
DAY = 86_400.0
STEP_S = 600.0
T_END_S = 175 * DAY
R_EARTH = 6_378_137.0
ARRAY_W = 10.0
FIXTURES = pathlib.Path(__file__).resolve().parent / "fixtures"


@pytest.fixture(scope="module")
def power_fmu(tmp_path_factory):
    sys.path.insert(0, str(FIXTURES))
    from build_power_source import build

    return str(build(str(tmp_path_factory.mktemp("power"))))


def ssp_for(stagesim_bin, fmu_path, out, *sets):
    args = [stagesim_bin, "--json", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args + ["ssp", "--fmu", fmu_path], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return str(out / "StagedPropulsion.ssp")


@pytest.fixture(scope="module")
def ssp(stagesim_bin, fmu_path, tmp_path_factory):
    return ssp_for(stagesim_bin, fmu_path, tmp_path_factory.mktemp("ssp"))


@pytest.fixture(scope="module")
def design_fmu(ssp, tmp_path_factory):
    """The FMU inside the archive, unpacked (what the archive's system runs)."""
    d = tmp_path_factory.mktemp("ssp-unpacked")
    zipfile.ZipFile(ssp).extractall(d)
    return str(d / "resources/StagedPropulsion.fmu")


def refs(execution, index):
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def run_system(ssp_path, power_fmu, array_w, eclipses):
    """libcosim: the archive's system plus the power source, to T_END_S at STEP_S. Returns the
    escape time (end of the first step where the specific energy is >= 0), the propulsion's power.available
    samples, its last power.energyDrawn and the source's energy.delivered."""
    ex = CosimExecution.from_ssp_file(ssp_path=ssp_path, step_size=int(STEP_S * NS))
    prop = ex.slave_index_from_instance_name("propulsion")
    power = ex.add_local_slave(CosimLocalSlave(fmu_path=power_fmu, instance_name="power"))
    pv, sv = refs(ex, prop), refs(ex, power)
    assert ex.real_initial_value(slave_index=power, variable_reference=sv["arrayPower"], value=array_w)
    assert ex.boolean_initial_value(slave_index=power, variable_reference=sv["eclipses"], value=eclipses)
    # connect_real_variables returns libcosim's C status: 0 is success.
    for name in ["orbit.r", "orbit.theta"]:
        assert ex.connect_real_variables(prop, pv[name], power, sv[name]) == 0
    assert ex.connect_real_variables(power, sv["power.available"], prop, pv["power.available"]) == 0
    n = int(T_END_S / STEP_S)
    last = CosimObserver.create_last_value()
    # A buffer for every step (the default keeps the last 10 000 only).
    series = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(last)
    ex.add_observer(series)
    series.start_time_series(prop, pv["orbit.specificEnergy"], CosimVariableType.REAL)
    series.start_time_series(prop, pv["power.available"], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(T_END_S * NS)), "libcosim stopped early"
    # (libcosimpy has no Boolean time series: orbit.escaped is specificEnergy >= 0.)
    t, _, energy = series.time_series_real_samples(prop, pv["orbit.specificEnergy"], 1, n)
    _, _, available = series.time_series_real_samples(prop, pv["power.available"], 1, n)
    assert len(energy) == len(available) == n, (len(energy), n)
    first = next(i for i, e in enumerate(energy) if e >= 0.0)
    drawn = last.last_real_values(prop, [pv["power.energyDrawn"]])[0]
    delivered = last.last_real_values(power, [sv["energy.delivered"]])[0]
    return {
        "escape_s": t[first] / NS,
        "available": np.array(available),
        "drawn_J": drawn,
        "delivered_J": delivered,
    }


@pytest.fixture(scope="module")
def standalone(design_fmu):
    """The design's FMU alone (power unlimited) in fmpy, sampled at the communication step."""
    res = simulate_fmu(design_fmu, stop_time=T_END_S, output_interval=STEP_S,
                       output=["orbit.r", "orbit.escaped", "power.energyDrawn", "deltaV"])
    first = int(np.argmax(res["orbit.escaped"]))
    assert res["orbit.escaped"][first]
    return {"t": res["time"], "r": res["orbit.r"], "escape_s": res["time"][first],
            "first": first, "deltaV": res["deltaV"][-1]}


def test_the_archive_is_valid_ssp_1_0(ssp, design_fmu, tmp_path):
    """FMPy's SSP reader validates the .ssd and the .ssv against the SSP 1.0 schemas."""
    from fmpy.ssp.ssd import read_ssd, read_ssv

    ssd = read_ssd(ssp, validate=True)
    (component,) = ssd.system.elements
    assert component.name == "propulsion" and component.source == "resources/StagedPropulsion.fmu"
    md = read_model_description(design_fmu)
    io = {v.name for v in md.modelVariables if v.causality in ("input", "output") and v.type != "Enumeration"}
    assert {c.name for c in component.connectors} == io
    zipfile.ZipFile(ssp).extractall(tmp_path)
    ps = read_ssv(str(tmp_path / "resources/StagedPropulsion.ssv"), validate=True)
    params = {v.name: v for v in md.modelVariables if v.causality == "parameter"}
    listed = {p.name for p in ps.parameters}
    assert listed == {n for n, v in params.items() if v.type != "Enumeration"}
    # Every value in the set is the FMU's start value (one design, one set of numbers).
    def number(x):
        text = str(x)
        return {"true": 1.0, "false": 0.0}[text] if text in ("true", "false") else float(text)

    for p in ps.parameters:
        assert number(p.value) == pytest.approx(number(params[p.name].start), rel=1e-15), p.name


def test_the_archive_runs_in_libcosim_as_fmpy_runs_its_fmu(ssp, design_fmu, standalone):
    ex = CosimExecution.from_ssp_file(ssp_path=ssp)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    prop = ex.slave_index_from_instance_name("propulsion")
    pv = refs(ex, prop)
    assert ex.simulate_until(target_time=int(T_END_S * NS))
    names = ["deltaV", "mass", "orbit.r", "orbit.theta", "ejection.time", "centerOfMass.z"]
    got = dict(zip(names, obs.last_real_values(prop, [pv[n] for n in names])))
    ref = simulate_fmu(design_fmu, stop_time=T_END_S, output_interval=3600.0, output=names)
    for n in names:
        assert got[n] == pytest.approx(ref[n][-1], rel=1e-9), n
    assert got["deltaV"] == pytest.approx(standalone["deltaV"], rel=1e-12)


def test_a_non_default_policy_and_pointing_run_as_reviewed_in_libcosim(stagesim_bin, fmu_path,
                                                                       tmp_path):
    """libcosim ignores Enumeration variables: the archive's FMU carries the design's values as
    start values, so velocity pointing and immediate eject hold there too."""
    path = ssp_for(stagesim_bin, fmu_path, tmp_path, "orbit.pointing=velocity",
                   "staging.policy=immediate-eject")
    ex = CosimExecution.from_ssp_file(ssp_path=path)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    prop = ex.slave_index_from_instance_name("propulsion")
    pv = refs(ex, prop)
    t = 100 * DAY
    assert ex.simulate_until(target_time=int(t * NS))
    got = obs.last_real_values(prop, [pv["orbit.r"], pv["thrust.radial"]])
    zipfile.ZipFile(path).extractall(tmp_path / "x")
    inner = str(tmp_path / "x/resources/StagedPropulsion.fmu")
    md = read_model_description(inner)
    starts = {v.name: v.start for v in md.modelVariables}
    assert starts["orbit.pointing"] == "2" and starts["staging.policy"] == "2"
    ref = simulate_fmu(inner, stop_time=t, output_interval=3600.0, output=["orbit.r", "thrust.radial"])
    assert got[0] == pytest.approx(ref["orbit.r"][-1], rel=1e-9)
    # Velocity pointing has a radial thrust component; angular pointing has none.
    assert got[1] != 0.0 and got[1] == pytest.approx(ref["thrust.radial"][-1], rel=1e-9)


def test_ample_power_gives_the_standalone_escape(ssp, power_fmu, standalone):
    run = run_system(ssp, power_fmu, array_w=100.0, eclipses=False)
    assert run["escape_s"] == standalone["escape_s"]
    assert np.all(run["available"] == 100.0)


def shadow_fraction(r):
    return np.where(r > R_EARTH, np.arcsin(np.minimum(R_EARTH / np.maximum(r, R_EARTH), 1.0)) / math.pi, 0.0)


def test_eclipses_delay_the_escape_by_the_shadowed_time(ssp, power_fmu, standalone):
    run = run_system(ssp, power_fmu, array_w=ARRAY_W, eclipses=True)
    t, r, k = standalone["t"], standalone["r"], standalone["first"]
    f = shadow_fraction(r[:k])
    predicted = float(np.sum(STEP_S / (1.0 - f)))
    delay = predicted - standalone["escape_s"]
    got = run["escape_s"] - standalone["escape_s"]
    print(f"escape: standalone {standalone['escape_s'] / DAY:.3f} d, with eclipses "
          f"{run['escape_s'] / DAY:.3f} d (later by {got / DAY:.3f} d; predicted {delay / DAY:.3f} d)")
    # A GEO shadow is 4.8 % of the orbit, less as the spiral grows: a delay of days.
    assert 2 * DAY < delay < 0.06 * standalone["escape_s"]
    assert got == pytest.approx(delay, rel=0.05)
    # Energy books: propulsion never draws more than it was given.
    given = float(np.sum(run["available"]) * STEP_S)
    print(f"energy: drawn {run['drawn_J'] / 1e6:.3f} MJ of {given / 1e6:.3f} MJ given "
          f"(source: {run['delivered_J'] / 1e6:.3f} MJ delivered)")
    assert run["drawn_J"] <= given
    assert run["drawn_J"] > 0.5 * given * 6.8 / ARRAY_W
    assert run["delivered_J"] == pytest.approx(given, rel=2e-3)


def python_master(design_fmu, power_fmu, array_w, step_s, t_end):
    """A Jacobi master loop over the two FMUs with fmpy, as libcosim steps them: outputs after a
    step become the other's inputs for the next. Returns the escape time (end of the first step
    with orbit.escaped)."""
    slaves = {}
    for name, path in [("propulsion", design_fmu), ("power", power_fmu)]:
        md = read_model_description(path)
        unzip = __import__("fmpy").extract(path)
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        slaves[name] = (s, {v.name: v.valueReference for v in md.modelVariables})
        if name == "power":
            s.setReal([slaves[name][1]["arrayPower"]], [array_w])
    for s, _ in slaves.values():
        s.exitInitializationMode()
    (p, pv), (q, qv) = slaves["propulsion"], slaves["power"]
    t = 0.0
    escape = None
    while t < t_end and escape is None:
        r, theta = p.getReal([pv["orbit.r"], pv["orbit.theta"]])
        available = q.getReal([qv["power.available"]])[0]
        q.setReal([qv["orbit.r"], qv["orbit.theta"]], [r, theta])
        p.setReal([pv["power.available"]], [available])
        p.doStep(currentCommunicationPoint=t, communicationStepSize=step_s)
        q.doStep(currentCommunicationPoint=t, communicationStepSize=step_s)
        t += step_s
        if p.getBoolean([pv["orbit.escaped"]])[0]:
            escape = t
    for s, _ in slaves.values():
        s.terminate()
        s.freeInstance()
    return escape


def test_a_python_master_over_fmpy_agrees_with_libcosim(ssp, design_fmu, power_fmu):
    run = run_system(ssp, power_fmu, array_w=ARRAY_W, eclipses=True)
    escape = python_master(design_fmu, power_fmu, ARRAY_W, STEP_S, T_END_S)
    # Both masters hand values over once per step; they may differ in when the very first
    # values pass, which shifts the shadow windows by at most a step.
    assert escape is not None
    print(f"escape: libcosim {run['escape_s']} s, Python master {escape} s")
    assert abs(escape - run["escape_s"]) <= 2 * STEP_S, (escape, run["escape_s"])


def test_the_archives_fmu_reads_its_start_values_and_refuses_a_bad_file(stagesim_bin, fmu_path,
                                                                       tmp_path):
    """fmi2Instantiate reads resources/start-values.txt: the values there (a design with another
    policy and stage count than the defaults) are the instance's parameters; a file the table
    refuses fails instantiation with the line named in the log."""
    from fmpy import extract

    path = ssp_for(stagesim_bin, fmu_path, tmp_path, "staging.policy=hold-and-eject",
                   "stages.count=9", "spacecraft.initial_mass_kg=4.5")
    zipfile.ZipFile(path).extractall(tmp_path / "x")
    design_fmu = str(tmp_path / "x/resources/StagedPropulsion.fmu")
    unzip = pathlib.Path(extract(design_fmu, unzipdir=str(tmp_path / "fmu")))
    md = read_model_description(design_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    starts = (unzip / "resources/start-values.txt").read_text()
    assert "staging.policy = holdAndEject" in starts and "stage.count = 9" in starts
    s = FMU2Slave(guid=md.guid, unzipDirectory=str(unzip),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="a")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    # holdAndEject is item 3; the defaults would give fireToLifetime (1) and 8 stages.
    assert s.getInteger([vr["staging.policy"], vr["stage.count"]]) == [3, 9]
    assert s.getReal([vr["spacecraft.initialMass"]])[0] == 4.5
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()
    (unzip / "resources/start-values.txt").write_text(starts.replace("stage.count = 9", "stage.count = 0"))
    messages = []
    from test_fmu import capturing_callbacks
    bad = FMU2Slave(guid=md.guid, unzipDirectory=str(unzip),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="b")
    with pytest.raises(Exception):
        bad.instantiate(callbacks=capturing_callbacks(messages))
    assert any("start-values.txt line" in m and "stage.count" in m for _, _, m in messages), messages


def test_the_archives_fmu_validates_and_its_state_round_trips_with_limited_power(design_fmu, tmp_path):
    from fmpy import extract
    from fmpy.validation import validate_fmu

    assert validate_fmu(design_fmu) == []
    md = read_model_description(design_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    unzip = extract(design_fmu, unzipdir=str(tmp_path / "fmu"))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="state")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0
    # 3 W, below the thrusters' 6.8 W: thrust and lifetime use at 44 %; past the first release.
    s.setReal([vr["power.available"]], [3.0])
    for _ in range(50):
        s.doStep(t, DAY)
        t += DAY
    assert s.getInteger([vr["stagesEjected"]])[0] >= 1
    assert s.getReal([vr["power.demand"]])[0] <= 3.0
    data = s.serializeFMUstate(s.getFMUstate())

    def rest():
        u = t
        for _ in range(10):
            s.doStep(u, DAY)
            u += DAY
        return s.getReal([vr[n] for n in outputs])

    first = rest()
    s.setFMUstate(s.deSerializeFMUstate(data))
    assert rest() == first
    s.terminate()
    s.freeInstance()


def test_an_orbit_inside_the_earth_is_refused_at_initialization(design_fmu, tmp_path):
    """The FMU refuses what the scenario refuses (one set of limits), with the reason logged."""
    from fmpy import extract
    from test_fmu import capturing_callbacks

    md = read_model_description(design_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(design_fmu, unzipdir=str(tmp_path / "fmu"))
    messages = []
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="low")
    s.instantiate(callbacks=capturing_callbacks(messages))
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["orbit.initialRadius"]], [6_400e3])
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert any("orbit.initialRadius" in m and "6478137 m" in m for _, _, m in messages), messages
    s.freeInstance()
