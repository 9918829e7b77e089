"""Trade studies and sharded Monte Carlos: `stagesim sweep` (CSV and Parquet), `stagesim.sweep`
and `stagesim.dask.sweep` on a two-process LocalCluster give the same table bit for bit; a
20 000-run separation study and the 1e6-sample hold-and-eject Monte Carlo sharded over the
cluster equal the single-process ones."""

import csv
import json
import math
import os
import subprocess

import numpy as np
import pyarrow.parquet as pq
import pytest

import stagesim
import stagesim.dask

SPEC = {
    "analyses": ["mission", "fuse"],
    "vary": {"stages.count": [4, 8], "staging.wire_material": ["ss304", "nichrome"]},
    "sample": {"points": 6, "seed": 5, "ranges": {"thruster.throttle": [0.4, 1.0], "staging.esr_ohm": [0.05, 0.5]}},
    "options": {"mission": {"mc_samples": 4000}},
    "collect": [
        "mission.achieves.delta_v_capability_m_s",
        "mission.success.probability",
        "mission.sizing.system_mass_kg",
        "mission.achieves.reaches_target",
        "fuse.check.outcome.energy.drawn_j",
    ],
}

SPEC_TOML = """
analyses = ["mission", "fuse"]
collect = [
    "mission.achieves.delta_v_capability_m_s",
    "mission.success.probability",
    "mission.sizing.system_mass_kg",
    "mission.achieves.reaches_target",
    "fuse.check.outcome.energy.drawn_j",
]
[vary]
"stages.count" = [4, 8]
"staging.wire_material" = ["ss304", "nichrome"]
[sample]
points = 6
seed = 5
[sample.ranges]
"thruster.throttle" = [0.4, 1.0]
"staging.esr_ohm" = [0.05, 0.5]
[options.mission]
mc_samples = 4000
"""


def equal_tables(a, b):
    assert a["keys"] == b["keys"] and a["collect"] == b["collect"] and a["errors"] == b["errors"]
    assert list(a["columns"]) == list(b["columns"])
    for k, x in a["columns"].items():
        y = b["columns"][k]
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and np.array_equal(x, y, equal_nan=True), k
        else:
            assert x == y, k


@pytest.fixture(scope="module")
def local():
    return stagesim.sweep(SPEC)


@pytest.fixture(scope="module")
def client():
    dd = pytest.importorskip("dask.distributed")
    # One rayon thread per worker process: two processes on two cores.
    os.environ["RAYON_NUM_THREADS"] = "1"
    try:
        cluster = dd.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    finally:
        del os.environ["RAYON_NUM_THREADS"]
    c = dd.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_the_sweep_is_the_grid_times_the_sample(local):
    cols = local["columns"]
    # The grid's keys, then the sample's, each in alphabetical order.
    assert local["keys"] == ["stages.count", "staging.wire_material", "staging.esr_ohm", "thruster.throttle"]
    assert len(cols["point"]) == 2 * 2 * 6 and all(e is None for e in local["errors"])
    # Physics along the trade: more stages deliver more Delta-V and weigh more at every other
    # value the same (the grid's first key varies slowest: point i and i + 12 differ only in it).
    dv, mass = cols["mission.achieves.delta_v_capability_m_s"], cols["mission.sizing.system_mass_kg"]
    assert np.all(dv[12:] > dv[:12]) and np.all(mass[12:] > mass[:12])
    assert set(np.unique(cols["mission.achieves.reaches_target"])) <= {0.0, 1.0}
    # The fuse does not care how many stages there are.
    e = cols["fuse.check.outcome.energy.drawn_j"]
    assert np.array_equal(e[12:], e[:12])


def test_the_command_writes_the_same_table_as_csv_and_parquet(local, cli, tmp_path):
    spec = tmp_path / "sweep.toml"
    spec.write_text(SPEC_TOML)
    out = tmp_path / "out"
    subprocess.run([cli.path, "--out", str(out), "sweep", str(spec)], check=True, capture_output=True)
    cols = local["columns"]
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(cols["point"])
    for name in local["collect"]:
        got = np.array([float(r[name]) if r[name] else math.nan for r in rows])
        assert np.array_equal(got, cols[name], equal_nan=True), name
    assert [r["staging.wire_material"] for r in rows] == cols["staging.wire_material"]
    t = pq.read_table(out / "sweep.parquet")
    assert t.column_names == ["point", *local["keys"], *local["collect"], "error"]
    assert t.column("stages.count").type == "int64" and t.column("staging.wire_material").type == "string"
    for k in ["point", "stages.count", "thruster.throttle", *local["collect"]]:
        assert np.array_equal(t.column(k).to_numpy(), np.asarray(cols[k]), equal_nan=True), k
    assert t.column("error").null_count == len(rows)
    assert (out / "sweep_mission_sizing_system_mass_kg.png").is_file()


def test_dask_gives_the_local_table_bit_for_bit(local, client):
    for per_task in (None, 1, 7):
        equal_tables(stagesim.dask.sweep(SPEC, client, points_per_task=per_task), local)


def test_a_sharded_20000_run_study_equals_the_single_process_one(client):
    # The last stage with a normal release scatter: half the time a run of the report's study
    # (stage 1, a fuse transient per run) takes, the same shard and merge code.
    options = {"runs": 20_000, "seed": 3, "stage": 8, "release": "sigma"}
    single = stagesim.analyse("study", None, raw=True, **options)
    sharded = stagesim.dask.study(client, None, raw=True, **options)
    assert json.dumps(sharded) == json.dumps(single)
    # The report's study (stage 1, the fuse transient per run) in uneven shards.
    small = {"runs": 300, "seed": 4}
    assert json.dumps(stagesim.dask.study(client, None, shards=7, raw=True, **small)) == json.dumps(
        stagesim.analyse("study", None, raw=True, **small)
    )


def test_the_hold_and_eject_monte_carlo_in_shards_equals_one_run(client):
    # The paper's Fig 9 case (5 stages, 1250 m/s, 75 % thrust after 100 h) at the paper's 1e6
    # samples per choice: 123 chunks of 8192, split over the cluster.
    paper = {"mission": {"target": "delta-v", "delta_v_m_s": 1250.0}, "stages": {"count": 5}}
    options = {"after_h": 100.0, "thrust_factor": 0.75, "samples": 1_000_000}
    single = stagesim.analyse("degrade", paper, raw=True, **options)
    for shards in (None, 5):
        sharded = stagesim.dask.degrade(client, paper, shards=shards, raw=True, **options)
        assert json.dumps(sharded) == json.dumps(single)
    # VALIDATION.md: the paper's 72.8 % / 99.9 %; ours 72.9 % / 99.87 % (0.3 pp).
    mc = single["monte_carlo"]
    assert abs(mc["immediate"]["success_probability"] - 0.729) < 0.003, mc["immediate"]["success_probability"]
    assert abs(mc["hold"]["success_probability"] - 0.9987) < 0.003, mc["hold"]["success_probability"]


def test_numpy_grids_and_whole_floats_for_a_count():
    t = stagesim.sweep({"analyses": ["nea"], "vary": {"stages.count": np.linspace(4, 8, 3)}})
    assert t["columns"]["stages.count"].tolist() == [4, 6, 8] and all(e is None for e in t["errors"])


def test_a_spec_mistake_is_a_stagesim_error():
    with pytest.raises(stagesim.StagesimError, match="`stages.cnt` is not a scenario key"):
        stagesim.sweep({"analyses": ["mission"], "vary": {"stages.cnt": [1]}})
    with pytest.raises(stagesim.StagesimError, match="unknown field `vari`"):
        stagesim.sweep({"analyses": ["mission"], "vari": {}})
    with pytest.raises(stagesim.StagesimError, match=r"\[options.mission\]: mission options: unknown field `mc_sample`"):
        stagesim.sweep({"analyses": ["mission"], "options": {"mission": {"mc_sample": 10}}})
    with pytest.raises(stagesim.StagesimError, match="in both"):
        stagesim.sweep({"analyses": ["nea"], "vary": {"thruster.throttle": [0.5]},
                        "sample": {"points": 2, "ranges": {"thruster.throttle": [0.3, 1.0]}}})
