"""Throughput of the separation study and of a sweep, locally and on a Dask LocalCluster of 1
and 2 worker processes (issue 24), printed as `BENCH` lines for `cargo xtask bench`.

Each worker process gets one rayon thread (RAYON_NUM_THREADS=1), so 2 workers use the 2 cores
the local run's rayon pool uses; the local figures are the native code's own parallelism.
Every figure is the median of 3 timed runs after a warm-up.
"""

import os
import statistics
import sys
import time


def bench(name, threads, f, work, unit, note=""):
    f()  # warm-up (and the cluster's first import of the module)
    times = []
    for _ in range(3):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    median = statistics.median(times)
    print(f"BENCH\t{name}\t{median:.4f}\ts\t{threads}\t{note}")
    print(f"BENCH\t  throughput\t{work / median:.1f}\t{unit}\t{threads}\t")
    sys.stdout.flush()
    return median


def main():
    import stagesim
    import stagesim.dask
    from dask.distributed import Client, LocalCluster

    runs = 4000
    study = {"runs": runs, "seed": 1}
    spec = {
        "analyses": ["mission"],
        "vary": {"stages.count": list(range(1, 21)), "thruster.throttle": [0.4 + 0.03 * k for k in range(21)]},
        "options": {"mission": {"mc_samples": 1000}},
        "collect": ["mission.achieves.delta_v_capability_m_s", "mission.sizing.system_mass_kg"],
    }
    points = 20 * 21
    cores = os.cpu_count() or 1
    local = bench(f"study: {runs} runs, one process (rayon)", cores, lambda: stagesim.analyse("study", **study), runs, "runs/s")
    sweep_local = bench(f"sweep: {points} points, one process (rayon)", cores, lambda: stagesim.sweep(spec), points, "points/s")
    os.environ["RAYON_NUM_THREADS"] = "1"
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
            t = bench(
                f"study: {runs} runs, LocalCluster {workers} worker(s)",
                workers,
                lambda: stagesim.dask.study(client, **study),
                runs,
                "runs/s",
            )
            print(f"BENCH\t  vs one process\t{local / t:.3f}\tx\t{workers}\tspeed relative to the local run")
            s = bench(f"sweep: {points} points, LocalCluster {workers} worker(s)", workers, lambda: stagesim.dask.sweep(spec, client), points, "points/s")
            print(f"BENCH\t  vs one process\t{sweep_local / s:.3f}\tx\t{workers}\tspeed relative to the local run")


if __name__ == "__main__":
    main()
