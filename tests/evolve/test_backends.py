"""Evaluation backends: local and Dask give the same numbers, and Dask survives a worker killed mid-batch."""

import importlib
import os
from pathlib import Path

import numpy as np
import pytest

from mjshift.evolve import (
    BACKENDS,
    Afpo,
    AfpoConfig,
    DaskBackend,
    Encoding,
    LocalBackend,
    make_backend,
    run,
    travelling_wave,
)

distributed = pytest.importorskip("distributed")

AFPO = Afpo(AfpoConfig(population=6), Encoding("phase", grid_shape=(4, 4, 3)))


@pytest.fixture(scope="module")
def thread_cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=":0") as cluster:
        yield cluster


@pytest.fixture(scope="module")
def phenotypes():
    rng = np.random.default_rng(0)
    return [c.phenotype for c in AFPO.ask(AFPO.init(), rng)] * 2


@pytest.fixture
def helpers(monkeypatch):
    """The misbehaving evaluation functions, importable by name here and on worker processes started later
    (they are spawned with this process's sys.path)."""
    monkeypatch.syspath_prepend(str(Path(__file__).parent))
    return importlib.import_module("evolve_worker_helpers")


def test_same_seed_same_run_on_every_backend(tmp_path, thread_cluster):
    local = run(AFPO, travelling_wave, 4, seed=11, run_dir=tmp_path / "local")
    with distributed.Client(thread_cluster) as client:
        dask = run(AFPO, travelling_wave, 4, seed=11, backend=DaskBackend(client), run_dir=tmp_path / "dask")
    assert dask.champion == local.champion and dask.state == local.state
    assert (tmp_path / "dask" / "log.csv").read_bytes() == (tmp_path / "local" / "log.csv").read_bytes()


def test_dask_by_scheduler_address_in_chunks_keeps_the_order(thread_cluster, phenotypes):
    backend = make_backend("dask", scheduler=thread_cluster.scheduler_address, chunk_size=5)
    try:
        np.testing.assert_array_equal(backend.evaluate(travelling_wave, phenotypes), travelling_wave(phenotypes))
    finally:
        backend.close()


def test_dask_retries_a_chunk_that_raised(tmp_path, thread_cluster, phenotypes, helpers):
    with distributed.Client(thread_cluster) as client:
        backend = DaskBackend(client, chunk_size=3, timeout=60)
        fitness = backend.evaluate(helpers.FailOnce(str(tmp_path / "failed")), phenotypes)
    np.testing.assert_array_equal(fitness, travelling_wave(phenotypes))


def test_dask_reschedules_the_chunks_of_a_worker_killed_mid_batch(tmp_path, phenotypes, helpers):
    marker = tmp_path / "killed"
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=50
    ) as cluster, distributed.Client(cluster) as client:
        pids = set(client.run(os.getpid).values())
        backend = DaskBackend(client, chunk_size=2, timeout=60)
        fitness = backend.evaluate(helpers.KillWorkerOnce(str(marker)), phenotypes)
        assert marker.exists()  # a worker did die
        assert set(client.run(os.getpid).values()) != pids
    np.testing.assert_array_equal(fitness, travelling_wave(phenotypes))


def test_backend_errors_are_clear(thread_cluster, phenotypes):
    assert set(BACKENDS) == {"local", "dask"}
    with pytest.raises(KeyError, match="unknown evaluation backend 'mpi'.*local, dask"):
        make_backend("mpi")
    with pytest.raises(ValueError, match=r"one fitness per phenotype, shape \(12,\)"):
        LocalBackend().evaluate(lambda batch: [0.0], phenotypes)
    with distributed.Client(thread_cluster) as client:
        with pytest.raises(TypeError, match="picklable module-level evaluation function"):
            DaskBackend(client).evaluate(lambda batch: [0.0] * len(batch), phenotypes)
        with pytest.raises(ValueError, match="chunk_size"):
            DaskBackend(client, chunk_size=0)


def test_dask_gives_up_on_a_batch_after_its_timeout(thread_cluster, phenotypes, helpers):
    with distributed.Client(thread_cluster) as client:
        with pytest.raises(TimeoutError):
            DaskBackend(client, timeout=0.2).evaluate(helpers.Sleep(1.0), phenotypes)
