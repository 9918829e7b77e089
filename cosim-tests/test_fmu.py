"""Co-simulation tests of the packaged StagedPropulsion FMU with fmpy (issue 8, cosim-tests).

Physics references are derived here from the closed forms: each stage of the baseline carries
F L / c of fuel, so at full thrust it fires exactly its lifetime L and gives c ln(m_s / (m_s - F L / c))
(paper eq 4, rocket equation per stage); between stages the dry mass and nothing else leaves.
"""

import json
import math
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

G0 = 9.80665
HOUR = 3600.0


def capturing_callbacks(messages):
    """fmi2CallbackFunctions whose logger (behind fmpy's printf proxy) appends
    (status, category, message) to `messages`."""
    from ctypes import byref
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    def logger(env, instance_name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    return cb


def start(md, unzipdir, name="inst", params=None):
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for (kind, ref, value) in params or []:
        getattr(s, "set" + kind)([ref], [value])
    s.exitInitializationMode()
    return s


def reals(s, vr, names):
    return dict(zip(names, s.getReal([vr[n] for n in names])))


def test_validate_fmu_reports_nothing(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description(md):
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate and cs.canNotUseMemoryManagementFunctions
    units = {u.name: u for u in md.unitDefinitions}
    assert {d.name for d in units["s"].displayUnits} >= {"h"}
    assert {d.name for d in units["m"].displayUnits} >= {"km"}
    assert {t.name for t in md.typeDefinitions} >= {"StagingPolicy", "WireMaterial", "Pointing", "StagingState"}
    names = {v.name for v in md.modelVariables}
    for n in ["stage.lifetime", "throttle", "thrustFactor", "thrustEnable", "ejectCommand", "deltaV",
              "orbit.escaped", "staging.fuseTime", "successProbability", "holdTimeRequired"]:
        assert n in names


def baseline_stage_delta_v(md):
    """Delta-V of each full stage of the baseline (rocket equation per stage, mass drop after)."""
    start_of = {v.name: float(v.start) for v in md.modelVariables if v.start is not None
                and v.type == "Real"}
    m = start_of["spacecraft.initialMass"]
    dry, fuel = start_of["stage.dryMass"], start_of["stage.fuelMass"]
    c = start_of["thruster.specificImpulse"] * G0
    out = []
    for _ in range(8):
        out.append(c * math.log(m / (m - fuel)))
        m -= fuel + dry
    return out, c, start_of


def test_default_experiment_escapes_with_the_closed_form_delta_v(fmu_path, md):
    res = simulate_fmu(fmu_path, output=["deltaV", "stagesEjected", "orbit.escaped", "orbit.specificEnergy",
                                         "totalFiringTime", "mass"])
    esc = np.nonzero(res["orbit.escaped"])[0]
    assert len(esc) > 0, "the default experiment must end after the GEO escape"
    i = esc[0]
    assert res["orbit.specificEnergy"][i] >= 0.0 > res["orbit.specificEnergy"][i - 1]
    # Delta-V at the output point just after escape = full stages fired + the partial one (eq 4).
    dv_stages, c, p = baseline_stage_delta_v(md)
    fired = res["totalFiringTime"][i]
    lifetime = p["stage.lifetime"]
    n_full = int(fired // lifetime)
    ejected = int(res["stagesEjected"][i])
    assert ejected == n_full
    m_s = p["spacecraft.initialMass"] - n_full * (p["stage.dryMass"] + p["stage.fuelMass"])
    flow = p["thruster.thrust"] / c
    partial = c * math.log(m_s / (m_s - flow * (fired - n_full * lifetime)))
    assert res["deltaV"][i] == pytest.approx(sum(dv_stages[:n_full]) + partial, rel=1e-9)
    # VALIDATION.md "GEO escape, baseline": eq 27 gives 2695 m/s and 7.55 stages for constant
    # acceleration; with the mass falling as fuel burns and stages drop, escape needs slightly less
    # firing. The escape Delta-V stays within 3 % of eq 27 and needs 8 stages (7 ejected + the 8th).
    assert res["deltaV"][i] == pytest.approx(2695.0, rel=0.03)
    assert ejected == 7


def test_default_experiment_matches_stagesim_escape(fmu_path, stagesim_bin):
    """The default experiment (orbit on, baseline, angular pointing) against `stagesim escape
    --staged --json` (staging::trajectory, DOP853 at rtol = atol = 1e-10, the same baseline).

    The FMU coasts while each spent stage is released (capacitor charging and fusing, thrust off);
    the trajectory model drops stages instantly. So the comparison is on the firing clock: at the
    first 60 s output point after escape, the FMU's firing time minus the partial step must bracket
    stagesim's escape firing time, and Delta-V and the stage count must agree. Tolerance: one output
    interval of firing (60 s in 13.2e6 s) plus the coast-induced trajectory change, measured at
    ~1e-6 relative; asserted at 1e-5.
    """
    staged = json.loads(subprocess.run([stagesim_bin, "escape", "--staged", "--json"], check=True,
                                       capture_output=True, text=True).stdout)["staged"]
    assert staged["escaped"]
    ref = staged["run"]
    res = simulate_fmu(fmu_path, output_interval=60.0,
                       output=["orbit.escaped", "totalFiringTime", "deltaV", "stagesEjected"])
    i = np.nonzero(res["orbit.escaped"])[0][0]
    fired_before, fired_after = res["totalFiringTime"][i - 1], res["totalFiringTime"][i]
    assert fired_after - fired_before == pytest.approx(60.0, rel=1e-9), "thrust was on across escape"
    tol = 1e-5 * ref["firing_time_s"]
    assert fired_before - tol <= ref["firing_time_s"] <= fired_after + tol
    assert res["deltaV"][i - 1] - 1e-5 * ref["delta_v_m_s"] <= ref["delta_v_m_s"] \
        <= res["deltaV"][i] + 1e-5 * ref["delta_v_m_s"]
    # Stages used: the ones ejected before escape plus the one firing at escape.
    assert ref["stages"][-1]["reason"] == "escape"
    assert int(res["stagesEjected"][i]) + 1 == len(ref["stages"]) == 8
    # Escape time on the mission clock = firing time + the coasts of 7 releases (each charge plus
    # fuse time, a few minutes): within one output interval plus 7 coasts of stagesim's.
    coast = res["time"][i] - fired_after
    assert 0.0 < coast < 7 * 3600.0
    assert res["time"][i - 1] - tol <= staged["escape_time_s"] + coast <= res["time"][i] + tol


def run(s, vr, dts, inputs=None):
    t = 0.0
    for k, dt in enumerate(dts):
        if inputs:
            inputs(s, t, k)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=float(dt))
        t += dt
    return t


OUT = ["mass", "deltaV", "fuelMass", "totalFiringTime", "stageFiringTime"]


def test_variable_steps_match_fixed_steps(md, unzipdir, vr):
    rng = np.random.default_rng(7)
    total = 40 * 24 * HOUR
    dts = rng.uniform(60.0, 5 * HOUR, 2000)
    dts = dts[np.cumsum(dts) < total]
    dts = np.append(dts, total - dts.sum())
    a = start(md, unzipdir, "a", [("Boolean", vr["orbit.enabled"], False)])
    b = start(md, unzipdir, "b", [("Boolean", vr["orbit.enabled"], False)])
    run(a, vr, dts)
    run(b, vr, [10 * 24 * HOUR] * 4)
    ra, rb = reals(a, vr, OUT), reals(b, vr, OUT)
    for n in OUT:
        assert ra[n] == pytest.approx(rb[n], rel=1e-9, abs=1e-9), n
    assert a.getInteger([vr["stagesEjected"]]) == b.getInteger([vr["stagesEjected"]])
    for s in (a, b):
        s.terminate()
        s.freeInstance()


def test_thrust_factor_drop_holds_for_analytic_hold_time(md, unzipdir, vr):
    """VALIDATION.md hold-and-eject row: 5 stages, 1250 m/s, stage 1 drops to zeta = 0.75 after
    100 h: t_n^+ = 342 h (no-fuel mass average, thesis eq 3.66), tolerance 1 h. The stage then
    fires exactly 100 h + t_n^+ and is released."""
    s = start(md, unzipdir, "hold", [("Boolean", vr["orbit.enabled"], False),
                                    ("Integer", vr["stage.count"], 5),
                                    ("Real", vr["mission.deltaVTarget"], 1250.0),
                                    ("Integer", vr["staging.policy"], 3)])
    run(s, vr, [100 * HOUR])
    s.setReal([vr["thrustFactor"]], [0.75])
    s.doStep(100 * HOUR, 60.0)
    hold = s.getReal([vr["holdTimeRequired"]])[0] + 60.0
    assert abs(hold / HOUR - 342.0) <= 1.0
    t = 100 * HOUR + 60.0
    s.doStep(t, hold - 120.0)
    t += hold - 120.0
    assert s.getInteger([vr["stagingState"]])[0] == 1  # still firing
    s.doStep(t, 120.0)
    t += 120.0
    assert s.getInteger([vr["stagingState"]])[0] in (2, 3)  # charging or fusing
    assert s.getReal([vr["totalFiringTime"]])[0] == pytest.approx(100 * HOUR + hold, rel=1e-9)
    s.doStep(t, 10 * HOUR)
    assert s.getInteger([vr["stagesEjected"]])[0] == 1


def test_missed_thrust_pauses_firing(md, unzipdir, vr):
    s = start(md, unzipdir, "miss", [("Boolean", vr["orbit.enabled"], False)])
    run(s, vr, [10 * HOUR])
    before = reals(s, vr, OUT)
    s.setBoolean([vr["thrustEnable"]], [False])
    s.doStep(10 * HOUR, 5 * HOUR)
    during = reals(s, vr, OUT)
    assert during == before  # nothing burns, no lifetime consumed
    s.setBoolean([vr["thrustEnable"]], [True])
    s.doStep(15 * HOUR, 5 * HOUR)
    assert reals(s, vr, OUT)["totalFiringTime"] == pytest.approx(15 * HOUR, rel=1e-12)


def test_eject_command_releases_stage_with_its_fuel(md, unzipdir, vr):
    s = start(md, unzipdir, "eject", [("Boolean", vr["orbit.enabled"], False)])
    run(s, vr, [50 * HOUR])
    m0 = reals(s, vr, ["mass"])["mass"]
    fuel_per_stage = s.getReal([vr["stage.fuelMass"]])[0]
    s.setBoolean([vr["ejectCommand"]], [True])
    s.doStep(50 * HOUR, 2 * HOUR)
    assert s.getInteger([vr["stagesEjected"]])[0] == 1
    r = reals(s, vr, ["mass", "stageFiringTime"])
    flow = 0.64e-3 / (1000 * G0)
    fuel_left_stage1 = fuel_per_stage - flow * 50 * HOUR
    # mass = before - dry - unburnt fuel - what stage 2 burnt since it started
    burnt2 = flow * r["stageFiringTime"]
    assert r["mass"] == pytest.approx(m0 - 0.1 - fuel_left_stage1 - burnt2, rel=1e-6)


def test_state_save_restore_and_serialize(md, unzipdir, vr):
    s = start(md, unzipdir, "state")
    run(s, vr, [24 * HOUR] * 5)
    st = s.getFMUstate()
    run_rest = lambda: (s.doStep(5 * 24 * HOUR, 3 * 24 * HOUR), reals(s, vr, OUT + ["orbit.r", "orbit.theta"]))[1]
    first = run_rest()
    s.setFMUstate(st)
    second = run_rest()
    assert first == second
    data = s.serializeFMUstate(st)
    st2 = s.deSerializeFMUstate(data)
    s.setFMUstate(st2)
    third = run_rest()
    assert third == first
    s.freeFMUstate(st)
    s.freeFMUstate(st2)
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException):
        s.deSerializeFMUstate(b"garbage" * 10)


def test_reset_and_two_instances(md, unzipdir, vr):
    a = start(md, unzipdir, "one", [("Boolean", vr["orbit.enabled"], False)])
    b = start(md, unzipdir, "two", [("Boolean", vr["orbit.enabled"], False),
                                   ("Real", vr["thruster.thrust"], 1.28e-3)])
    run(a, vr, [10 * HOUR])
    run(b, vr, [10 * HOUR])
    da, db = reals(a, vr, ["deltaV"])["deltaV"], reals(b, vr, ["deltaV"])["deltaV"]
    assert db > 1.9 * da  # b's thrust is doubled; a is unaffected by b
    a.reset()
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    a.setBoolean([vr["orbit.enabled"]], [False])
    a.exitInitializationMode()
    run(a, vr, [10 * HOUR])
    assert reals(a, vr, ["deltaV"])["deltaV"] == da


def test_robustness(md, unzipdir, vr):
    from fmpy.fmi1 import FMICallException
    messages = []
    cb = capturing_callbacks(messages)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    s.instantiate(callbacks=cb)
    with pytest.raises(FMICallException):
        s.doStep(0.0, 1.0)  # wrong state
    assert "fmi2DoStep" in messages[-1][2] and "illegal call in state 'instantiated'" in messages[-1][2]
    assert messages[-1][1] == "logStatusError"
    s.reset()
    with pytest.raises(FMICallException):
        s.setReal([vr["stage.lifetime"]], [-5.0])  # out of range
    assert "stage.lifetime = -5 s is out of range" in messages[-1][2]
    s.reset()
    with pytest.raises(FMICallException):
        s.setReal([vr["throttle"]], [float("nan")])
    assert "throttle = NaN is not finite" in messages[-1][2]
    s.reset()
    with pytest.raises(FMICallException):
        s.setReal([99999], [1.0])  # unknown value reference
    assert "unknown value reference 99999" in messages[-1][2]
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["stage.count"]], [40])  # 40 stages outweigh the 4 kg spacecraft
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "spacecraft.initialMass" in messages[-1][2]
    # A `%` in a message reaches the printf-style logger intact.
    s.reset()
    with pytest.raises(FMICallException):
        s.setDebugLogging(True, ["100%s"])
    assert "'100%s'" in messages[-1][2]
    s.freeInstance()


def slave(md, unzipdir, name, messages=None, logging_on=False):
    """An instantiated FMU2Slave; with `messages`, its log is captured there."""
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    cb = capturing_callbacks(messages) if messages is not None else None
    s.instantiate(callbacks=cb, loggingOn=logging_on)
    s._keep_callbacks = cb  # the ctypes callbacks must outlive the instance
    return s


def test_first_sample_reflects_start_values_of_inputs(fmu_path):
    """Issue 15 item 1: with thrustEnable = false as a start value, the outputs at t = 0 (and
    after) show no thrust, not the thrust of the default inputs."""
    res = simulate_fmu(fmu_path, stop_time=2 * HOUR, output_interval=HOUR,
                       start_values={"thrustEnable": False, "orbit.enabled": False},
                       output=["thrust", "massFlow", "acceleration"])
    assert res["time"][0] == 0.0
    for name in ["thrust", "massFlow", "acceleration"]:
        assert list(res[name]) == [0.0] * len(res), name


def test_inputs_set_in_initialization_mode_shape_the_first_outputs(md, unzipdir, vr):
    s = start(md, unzipdir, "init-inputs", [("Boolean", vr["orbit.enabled"], False),
                                             ("Real", vr["throttle"], 0.5)])
    thrust = s.getReal([vr["thrust"]])[0]
    assert thrust == pytest.approx(0.5 * 0.64e-3, rel=1e-12)
    s.freeInstance()


def test_step_past_stop_time_is_an_error(md, unzipdir, vr):
    """Issue 15 item 6: with stopTimeDefined, fmi2DoStep past stopTime returns fmi2Error and says
    why; up to stopTime it runs."""
    from fmpy.fmi1 import FMICallException
    messages = []
    s = slave(md, unzipdir, "stop", messages)
    s.setupExperiment(startTime=0.0, stopTime=2 * HOUR)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, HOUR)
    s.doStep(HOUR, HOUR)
    with pytest.raises(FMICallException):
        s.doStep(2 * HOUR, 60.0)
    assert messages[-1][1] == "logStatusError"
    assert "fmi2DoStep" in messages[-1][2] and "stopTime = 7200 s" in messages[-1][2]
    s.freeInstance()


def test_logging_on_traces_events_not_calls(md, unzipdir, vr):
    """Issue 15 item 8: loggingOn (and fmi2SetDebugLogging without categories) gives events and
    errors; a message per FMI call only when the importer asks for logCalls."""
    messages = []
    s = slave(md, unzipdir, "quiet", messages, logging_on=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 600 * HOUR)  # crosses the first staging
    s.setDebugLogging(True, [])
    s.doStep(600 * HOUR, HOUR)
    categories = {c for (_, c, _) in messages}
    assert "logCalls" not in categories, messages[:5]
    assert "logEvents" in categories
    s.setDebugLogging(True, ["logCalls"])
    s.doStep(601 * HOUR, HOUR)
    assert ("logCalls", "fmi2DoStep") in {(c, m) for (_, c, m) in messages}
    s.freeInstance()


def test_status_messages_name_the_kind_passed(md, unzipdir, vr):
    """Issue 15 item 10: fmi2GetStringStatus (and the other fmi2Get*Status) name the kind they
    were given, not fmi2PendingStatus whatever it was."""
    from ctypes import byref, c_int, c_double
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2String
    messages = []
    s = slave(md, unzipdir, "status", messages)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    names = ["fmi2DoStepStatus", "fmi2PendingStatus", "fmi2LastSuccessfulTime", "fmi2Terminated"]
    for kind, name in enumerate(names):
        with pytest.raises(FMICallException):
            s.fmi2GetStringStatus(s.component, kind, byref(fmi2String(b"")))
        assert f"status kind {name}" in messages[-1][2], (kind, messages[-1])
        s.reset()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.fmi2GetStringStatus(s.component, 99, byref(fmi2String(b"")))
    assert "status kind 99 (not an fmi2StatusKind)" in messages[-1][2]
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.fmi2GetRealStatus(s.component, 3, byref(c_double()))
    assert "fmi2Terminated" in messages[-1][2] and "fmi2GetBooleanStatus" in messages[-1][2]
    # The status functions are for after initialization only (state table).
    s.reset()
    with pytest.raises(FMICallException):
        s.fmi2GetBooleanStatus(s.component, 3, byref(c_int()))
    assert "illegal call in state 'instantiated'" in messages[-1][2]
    s.freeInstance()


def test_stale_handles_are_refused(md, unzipdir, vr):
    """Issue 15 item 9: a call on a freed instance returns fmi2Error and a second
    fmi2FreeInstance is a no-op (the handle is looked up, not read: `cargo test -p fmu --test
    abi` checks that under valgrind)."""
    from fmpy.fmi1 import FMICallException
    s = slave(md, unzipdir, "stale")
    c = s.component
    s.fmi2FreeInstance(c)
    s.fmi2FreeInstance(c)
    with pytest.raises(FMICallException):
        s.fmi2DoStep(c, 0.0, 1.0, 1)
    with pytest.raises(FMICallException):
        s.fmi2Reset(c)
    s.freeLibrary()
