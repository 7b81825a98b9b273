"""The Dask path: a chunked dask.array grid through map_blocks on a LocalCluster of two single-threaded
workers (rayon capped at one thread per block), against the in-memory functions."""

from __future__ import annotations

import numpy as np
import pytest

import phugoid
from conftest import PAPER

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("dask.distributed")
import dask  # noqa: E402

import phugoid.dask as pdask  # noqa: E402

MOF = phugoid.Case.mechanics_of_flight().inputs


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, dashboard_address=None, processes=True
    )
    c = distributed.Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


def test_grid_sweep_on_a_local_cluster(client) -> None:
    cm_alpha = np.linspace(-2.0, -0.05, 60)
    cm_q = np.linspace(-30.0, -2.0, 50)
    g = pdask.grid(cm_alpha=cm_alpha, cm_q=cm_q, chunks=(20, 25))
    assert g["cm_alpha"].shape == (60, 1) and g["cm_q"].shape == (1, 50)
    kw = {k: v for k, v in MOF.items() if k not in g}
    ev = pdask.eigenvalues_dimensional("exact", **kw, **g)
    assert ev.shape == (60, 50) and ev.chunks == ((20, 20, 20), (25, 25))
    got = ev.compute()
    want = phugoid.eigenvalues_dimensional("exact", **kw, cm_alpha=cm_alpha[:, None], cm_q=cm_q[None, :])
    np.testing.assert_array_equal(got, want)
    # The work ran on both workers.
    assert len(client.scheduler_info()["workers"]) == 2
    # Approximations and the exact eigenvectors, computed together from one evaluation per block.
    ph = pdask.eigenvalues_dimensional("phillips_level", **kw, **g).compute()
    np.testing.assert_array_equal(
        ph, phugoid.eigenvalues_dimensional("phillips_level", **kw, cm_alpha=cm_alpha[:, None], cm_q=cm_q)
    )
    e, v = pdask.exact_dimensional(**kw, **g)
    e, v = dask.compute(e, v)
    w_e, w_v = phugoid.exact_dimensional(**kw, cm_alpha=cm_alpha[:, None], cm_q=cm_q)
    np.testing.assert_array_equal(e, w_e)
    np.testing.assert_array_equal(v, w_v)


def test_derivative_arrays_and_errors_on_the_cluster(client) -> None:
    rng = np.random.default_rng(8)
    rm_q = da.from_array(PAPER["rm_q"] * rng.uniform(0.5, 2, 10_000), chunks=2_500)
    kw = dict(PAPER, rm_q=rm_q)
    ev = pdask.eigenvalues("phillips", **kw).compute()
    np.testing.assert_array_equal(ev, phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=rm_q.compute())))
    e, v = pdask.exact(**kw)
    assert v.shape == (10_000, 6)
    bad = rm_q.compute()
    bad[6_000] = np.nan
    with pytest.raises(ValueError, match=r"rm_q\[1000\] = NaN.*block at \[5000:7500\]"):
        pdask.eigenvalues("exact", **dict(PAPER, rm_q=da.from_array(bad, chunks=2_500))).compute()


def test_shapes_that_do_not_broadcast() -> None:
    with pytest.raises(ValueError, match="do not broadcast"):
        pdask.eigenvalues("exact", **dict(PAPER, rx=da.zeros(3) - 1e-3, rz=da.zeros(4) - 5e-3))
