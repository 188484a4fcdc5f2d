#!/usr/bin/python3
"""How far do arm-timing errors move the entry of a designed dive?  A scan of many perturbed
dives on Dask distributed (docs/distributed.md).

The designed one-arm dive (1.5 somersaults, 2 twists in 1.7 s) is perturbed at random: the
arm drop starts late by |e1|, the arm returns early or late by e2, and each move lasts 1 + e3
(resp. 1 + e4) times as long, with e1, e2 ~ N(0, sigma_t) and e3, e4 ~ N(0, sigma_d). Every
perturbed dive is simulated and its entry compared with the design: somersault error (turns),
twist error (turns) and tilt at entry (degrees).

Work is cut into chunks with their own seeds, so the numbers do not depend on the cluster: a
local cluster, a remote one or no cluster at all (--no-dask) give the same result, bit for bit.

    /usr/bin/python3 examples/dask/arm_timing_errors.py --dives 1000000            # local cluster
    /usr/bin/python3 examples/dask/arm_timing_errors.py --scheduler tcp://HOST:8786  # a real one

On a real cluster every worker needs salto installed (make demo installs the Python module under
/usr/local) and the dive file at the same path, or pass --dive with a path they share.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

import salto

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DIVE = os.path.join(HERE, "..", "designed_1.5_somersaults_2_twists.yaml")


def arm_moves(design):
    """(coordinate, [(at, duration), ...]) of the dive's one moving coordinate, in s."""
    (coordinate, track), = design.to_dict()["motion"].items()
    return coordinate, [(m["at"], m["duration"]) for m in track["moves"]]


def perturbed(design, moves, rng, sigma_t, sigma_d):
    """The dive `design` with its two arm moves (arm_moves) retimed at random (module doc)."""
    coordinate, ((drop_at, drop_len), (back_at, back_len)) = moves
    e1, e2 = rng.normal(0.0, sigma_t, 2)
    e3, e4 = rng.normal(0.0, sigma_d, 2)
    return design.with_move_times({coordinate: [
        (drop_at + abs(e1), drop_len * (1 + e3)),  # the arm cannot drop before take-off
        (back_at + e2, back_len * (1 + e4))]})


def run_chunk(dive_path, seed, count, sigma_t, sigma_d):
    """Simulates `count` perturbed dives drawn with `seed`; returns their entry errors as an
    array of rows (somersault error in turns, twist error in turns, tilt at entry in degrees).
    Runs on a Dask worker: everything it needs comes in its arguments."""
    design = salto.load(dive_path)
    nominal = salto.simulate(design)
    moves = arm_moves(design)
    rng = np.random.default_rng(seed)
    dives = [perturbed(design, moves, rng, sigma_t, sigma_d) for _ in range(count)]
    # one thread per task: Dask runs one task per worker thread already
    final = salto.simulate_many(dives, threads=1, progress=False, final_only=True)
    return np.column_stack([final.somersaults - nominal.final.somersaults,
                            final.twists - nominal.final.twists, final.tilt_deg])


def chunks(dives, chunk_size, seed):
    """(seed, count) per chunk: the chunk seeds come from one SeedSequence, so the draw depends
    only on --seed, --dives and --chunk."""
    n = math.ceil(dives / chunk_size)
    seeds = np.random.SeedSequence(seed).generate_state(n)
    return [(int(seeds[k]), min(chunk_size, dives - k * chunk_size)) for k in range(n)]


def summary(errors):
    """Quantiles of |somersault error|, |twist error| and |tilt| at entry."""
    q = [0.5, 0.9, 0.99, 1.0]
    names = ["somersault_error_turns", "twist_error_turns", "entry_tilt_deg"]
    return {name: dict(zip(["median", "p90", "p99", "max"],
                           np.quantile(np.abs(errors[:, i]), q).tolist()))
            for i, name in enumerate(names)}


def scan(dive_path, dives, chunk_size, seed, sigma_t, sigma_d, client=None):
    """All chunks, on `client` (a dask.distributed.Client) or here when client is None; the
    entry errors in chunk order."""
    work = chunks(dives, chunk_size, seed)
    if client is None:
        parts = [run_chunk(dive_path, s, c, sigma_t, sigma_d) for s, c in work]
    else:
        futures = [client.submit(run_chunk, dive_path, s, c, sigma_t, sigma_d, pure=False)
                   for s, c in work]
        parts = client.gather(futures)
    return np.concatenate(parts)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dive", default=DEFAULT_DIVE, help="the designed dive file")
    p.add_argument("--dives", type=int, default=20000, help="perturbed dives in all")
    p.add_argument("--chunk", type=int, default=2000, help="dives per Dask task")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--sigma-t", type=float, default=0.02, help="timing error, s (default 0.02)")
    p.add_argument("--sigma-d", type=float, default=0.05,
                   help="relative duration error (default 0.05)")
    p.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://HOST:8786; "
                   "default: a local cluster with one worker process per core")
    p.add_argument("--no-dask", action="store_true", help="run in this process only")
    p.add_argument("--out", help="write the entry errors here (.npy)")
    a = p.parse_args(argv)
    if a.dives < 1 or a.chunk < 1:
        p.error("--dives and --chunk must be positive")
    dive_path = os.path.abspath(a.dive)
    start = time.perf_counter()
    if a.no_dask:
        errors = scan(dive_path, a.dives, a.chunk, a.seed, a.sigma_t, a.sigma_d)
        where = "this process"
    else:
        from dask.distributed import Client, LocalCluster
        if a.scheduler:
            client, cluster = Client(a.scheduler), None
        else:
            cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1,
                                   processes=True, dashboard_address=None)
            client = Client(cluster)
        try:
            errors = scan(dive_path, a.dives, a.chunk, a.seed, a.sigma_t, a.sigma_d, client)
            where = f"{len(client.scheduler_info()['workers'])} Dask workers"
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    seconds = time.perf_counter() - start
    if a.out:
        np.save(a.out, errors)
    print(json.dumps({"dives": a.dives, "where": where, "seconds": round(seconds, 2),
                      "sigma_t_s": a.sigma_t, "sigma_d": a.sigma_d, "entry": summary(errors)},
                     indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
