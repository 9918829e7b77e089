"""Sweeps and separation studies on a dask.distributed cluster, with the numbers of the local
run bit for bit whatever the number of workers.

A sweep's points and a study's runs are independent, and each draws its random numbers from
streams fixed by the spec's seeds and its own index (a sweep point takes the analyses' seeds,
study run ``i`` stream ``i`` of the seed), never from where or when it ran: the cluster gets
batches of points or ranges of runs, and the pieces are put back in order. The workers need the
stagesim package installed (the same wheel as the client). Each worker's native code runs on
rayon threads; give workers ``RAYON_NUM_THREADS`` equal to their threads to avoid
oversubscribing the cores.

>>> from dask.distributed import Client, LocalCluster          # doctest: +SKIP
>>> client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
>>> table = stagesim.dask.sweep(spec, client)                   # == stagesim.sweep(spec)
>>> study = stagesim.dask.study(client, runs=20_000)            # == stagesim.analyse("study", runs=20_000)
"""

from __future__ import annotations

import json
import math
from typing import Any, Mapping, Optional

from . import _json, _scenario_json, _stagesim, _table, arrays

__all__ = ["degrade", "study", "sweep"]


def _threads(client: Any) -> int:
    return max(1, sum(client.nthreads().values()))


def _sweep_rows(points: str, scenario: str, spec: str) -> str:
    return _stagesim.sweep_rows(scenario, spec, points)


def _study_shard(start: int, end: int, scenario: str, options: str) -> str:
    return _stagesim.study_shard(scenario, options, start, end)


def _degrade_shard(start: int, end: int, scenario: str, options: str) -> str:
    return _stagesim.degrade_shard(scenario, options, start, end)


def sweep(
    spec: Mapping[str, Any],
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    points_per_task: Optional[int] = None,
) -> dict:
    """:func:`stagesim.sweep` on the cluster behind ``client``: the points in batches of
    ``points_per_task`` (default: four batches per worker thread), the same table."""
    sc, sp = _scenario_json(scenario), _json(dict(spec))
    points = json.loads(_stagesim.sweep_points(sc, sp))
    size = points_per_task or max(1, math.ceil(len(points) / (4 * _threads(client))))
    batches = [json.dumps(points[i : i + size]) for i in range(0, len(points), size)]
    futures = client.map(_sweep_rows, batches, scenario=sc, spec=sp)
    rows = [row for part in client.gather(futures) for row in json.loads(part)]
    return _table(json.loads(_stagesim.sweep_table(sc, sp, json.dumps(rows))))


def study(
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    shards: Optional[int] = None,
    raw: bool = False,
    **options: Any,
) -> dict:
    """The separation study (``stagesim study``'s flags as keywords) on the cluster: its runs
    split into ``shards`` ranges (default: four per worker thread), merged into the same result
    as ``stagesim.analyse("study", scenario, **options)``, percentiles, bounds and drivers."""
    sc, opts = _scenario_json(scenario), _json(options)
    runs = _stagesim.study_run_count(opts)
    shards = max(1, min(runs, shards or 4 * _threads(client)))
    bounds = [runs * k // shards for k in range(shards + 1)]
    futures = client.map(_study_shard, bounds[:-1], bounds[1:], scenario=sc, options=opts)
    result = json.loads(_stagesim.study_merge(sc, opts, client.gather(futures)))
    return result if raw else arrays(result)


def degrade(
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    shards: Optional[int] = None,
    raw: bool = False,
    **options: Any,
) -> dict:
    """The degraded-stage decision (``stagesim degrade``'s flags as keywords) with its
    hold-and-eject Monte Carlo on the cluster: the samples' chunks (8192 each, chunk ``k`` drawing
    from stream ``k`` of the seed) split into ``shards`` ranges (default: four per worker thread)
    and merged in chunk order, the same result as ``stagesim.analyse("degrade", ...)``."""
    sc, opts = _scenario_json(scenario), _json(options)
    chunks = _stagesim.degrade_chunks(opts)
    shards = max(1, min(chunks, shards or 4 * _threads(client)))
    bounds = [chunks * k // shards for k in range(shards + 1)]
    futures = client.map(_degrade_shard, bounds[:-1], bounds[1:], scenario=sc, options=opts)
    result = json.loads(_stagesim.degrade_merge(sc, opts, client.gather(futures)))
    return result if raw else arrays(result)
