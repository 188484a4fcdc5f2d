"""The Dask example (examples/dask/arm_timing_errors.py, docs/distributed.md): a local cluster
gives the same entry errors, bit for bit, as the same chunks run in this process, and an
unperturbed dive lands exactly where the design does."""
import importlib.util
import os

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "dask", "arm_timing_errors.py")
DIVE = os.path.join(HERE, "..", "..", "examples", "designed_1.5_somersaults_2_twists.yaml")

spec = importlib.util.spec_from_file_location("arm_timing_errors", EXAMPLE)
example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(example)

distributed = pytest.importorskip("distributed")


def test_no_timing_error_lands_on_the_design():
    errors = example.run_chunk(DIVE, seed=1, count=3, sigma_t=0.0, sigma_d=0.0)
    assert np.array_equal(errors[:, :2], np.zeros((3, 2)))  # same dive, same bits
    assert np.all(np.abs(errors[:, 2]) < 1e-6)  # the design enters with no tilt (degrees)


def test_chunks_depend_only_on_seed_and_sizes():
    a = example.chunks(250, 100, 7)
    assert [c for _, c in a] == [100, 100, 50]
    assert a == example.chunks(250, 100, 7)
    assert a != example.chunks(250, 100, 8)


def test_local_cluster_matches_this_process():
    here = example.scan(DIVE, 240, 80, 2026, 0.02, 0.05)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    try:
        with distributed.Client(cluster) as client:
            there = example.scan(DIVE, 240, 80, 2026, 0.02, 0.05, client)
    finally:
        cluster.close()
    assert there.shape == (240, 3)
    assert np.array_equal(here, there)
    # timing errors of tens of ms move the entry, but by less than a tenth of a somersault
    assert 0 < np.max(np.abs(here[:, 0])) < 0.1
    assert np.max(np.abs(here[:, 1])) > 0


def test_command_line_summary(capsys):
    assert example.main(["--no-dask", "--dives", "20", "--chunk", "10"]) == 0
    out = capsys.readouterr().out
    assert '"dives": 20' in out and '"somersault_error_turns"' in out
