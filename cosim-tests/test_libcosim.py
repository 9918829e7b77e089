"""The packaged FMU in a second, FMI Library based importer: DNV's libcosim (PyPI `libcosimpy`).

The default experiment (the embedded baseline with its orbit, GEO escape) is run for 160 days at
communication steps of 60 s, 1 h and 1 day. The model resolves every staging event inside a step
and its orbit on its own step sequence, so the outputs at 160 days do not depend on the step: they
must agree with each other and with fmpy's run to 1e-9 relative, and the stack must have escaped
with 7 stages ejected, as `stagesim simulate` has it.

libcosim ignores FMI 2.0 Enumeration variables (it warns and leaves them at their start values):
the staging policy, wire material and topology and the pointing law then stay at the FMU's defaults
(documentation/index.html says so).
"""

import pytest
from fmpy import simulate_fmu

NS = 1_000_000_000
DAY = 86_400
T_END_S = 160 * DAY
OUTPUTS = ["deltaV", "mass", "totalFiringTime", "stagesEjected", "orbit.escaped", "orbit.r"]

libcosim = pytest.importorskip("libcosimpy", reason="libcosimpy is installed by cargo xtask setup")
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402


def run_libcosim(fmu_path, vr, md, step_s):
    """Runs the FMU in libcosim to T_END_S at `step_s`; the last value of each output."""
    execution = CosimExecution.from_step_size(step_s * NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="propulsion"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.simulate_until(T_END_S * NS), "libcosim stopped early"
    kinds = {v.name: v.type for v in md.modelVariables}
    out = {}
    for name in OUTPUTS:
        if kinds[name] == "Real":
            out[name] = observer.last_real_values(index, [vr[name]])[0]
        elif kinds[name] == "Integer":
            out[name] = observer.last_integer_values(index, [vr[name]])[0]
        else:
            out[name] = observer.last_boolean_values(index, [vr[name]])[0]
    return out


@pytest.fixture(scope="module")
def fmpy_reference(fmu_path):
    res = simulate_fmu(fmu_path, stop_time=T_END_S, output_interval=3600.0, output=OUTPUTS)
    return {name: res[name][-1] for name in OUTPUTS}


@pytest.mark.parametrize("step_s", [60, 3600, DAY])
def test_libcosim_runs_the_default_experiment_like_fmpy(fmu_path, md, vr, fmpy_reference, step_s):
    got = run_libcosim(fmu_path, vr, md, step_s)
    assert got["orbit.escaped"] and fmpy_reference["orbit.escaped"]
    assert int(got["stagesEjected"]) == int(fmpy_reference["stagesEjected"]) == 7
    for name in ["deltaV", "mass", "totalFiringTime", "orbit.r"]:
        assert got[name] == pytest.approx(fmpy_reference[name], rel=1e-9), name
