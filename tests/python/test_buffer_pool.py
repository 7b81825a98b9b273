"""The reuse of large output buffers (``phugoid.buffer_pool``): reused buffers give the same results, never
memory a live array or view still refers to, and the limit bounds what is kept."""

from __future__ import annotations

import gc

import numpy as np
import pytest

import phugoid
from conftest import generated_airplanes

# 10^5 points: 1.6 MB of eigenvalues and 9.6 MB of vectors, above the 1 MiB below which nothing is pooled.
N = 100_000


@pytest.fixture
def pool():
    """A pool emptied before and after the test, with the default limit restored."""
    limit, _ = phugoid.buffer_pool()
    phugoid.buffer_pool(0)
    phugoid.buffer_pool(256 << 20)
    yield
    phugoid.buffer_pool(0)
    phugoid.buffer_pool(limit)


def test_reused_buffers_give_the_same_results_and_never_alias(pool) -> None:
    d = generated_airplanes(N, seed=11)
    other = generated_airplanes(N, seed=12)
    ev1, v1 = phugoid.exact(**d)
    kept = (ev1.copy(), v1.copy())
    # While the first results live, a second call gets new memory and leaves them alone.
    ev2, v2 = phugoid.exact(**other)
    assert not np.shares_memory(ev1, ev2) and not np.shares_memory(v1, v2)
    np.testing.assert_array_equal(ev1, kept[0])
    np.testing.assert_array_equal(v1, kept[1])
    # Freed, their buffers are kept and the next call of the same size writes into them.
    del ev1, v1
    gc.collect()
    held = phugoid.buffer_pool()[1]
    assert held == kept[0].nbytes + kept[1].nbytes
    ev3, v3 = phugoid.exact(**d)
    assert phugoid.buffer_pool()[1] == 0
    np.testing.assert_array_equal(ev3, kept[0])
    np.testing.assert_array_equal(v3, kept[1])
    # The same numbers as into caller-owned arrays.
    out = (np.empty(N, complex), np.empty((N, 6), complex), np.empty(N, np.uint8))
    phugoid.exact(**d, out=out)
    np.testing.assert_array_equal(out[0], kept[0])
    np.testing.assert_array_equal(out[1], kept[1])
    # Results are ordinary writeable arrays.
    ev3[0] = 1.0
    assert ev3[0] == 1.0 and ev3.flags.writeable and v3.flags.c_contiguous


def test_a_view_keeps_its_buffer_from_reuse(pool) -> None:
    d = generated_airplanes(N, seed=13)
    ev, vectors = phugoid.exact(**d)
    view = vectors[::7, 2]
    kept = view.copy()
    del ev, vectors
    gc.collect()
    # Only the eigenvalue buffer came back (the view holds the vectors' buffer).
    assert phugoid.buffer_pool()[1] == N * 16
    for seed in (14, 15, 16):
        phugoid.exact(**generated_airplanes(N, seed=seed))
        np.testing.assert_array_equal(view, kept)
    del view
    gc.collect()
    # Now both vector buffers are kept: the loop's (new, since the view held the first) and the first.
    assert phugoid.buffer_pool()[1] == N * 16 + 2 * N * 96


def test_the_limit_bounds_what_is_kept(pool) -> None:
    d = generated_airplanes(N, seed=17)
    phugoid.buffer_pool(N * 16 + 1)  # room for the eigenvalues' buffer, not for the vectors'
    ev, vec = phugoid.exact(**d)
    del ev, vec
    gc.collect()
    assert phugoid.buffer_pool() == (N * 16 + 1, N * 16)
    # Zero frees what is kept and turns reuse off.
    assert phugoid.buffer_pool(0) == (0, 0)
    ev, vec = phugoid.exact(**d)
    del ev, vec
    gc.collect()
    assert phugoid.buffer_pool()[1] == 0
    # Small outputs are never kept.
    phugoid.buffer_pool(256 << 20)
    small = generated_airplanes(1_000, seed=18)
    ev, vec = phugoid.exact(**small)
    del ev, vec
    gc.collect()
    assert phugoid.buffer_pool()[1] == 0
    with pytest.raises(ValueError, match=r"limit = -1: expected a number of bytes >= 0"):
        phugoid.buffer_pool(-1)


def test_eigenvalues_reuse_too(pool) -> None:
    d = generated_airplanes(N, seed=19)
    first = phugoid.eigenvalues("exact", **d).copy()
    gc.collect()
    assert phugoid.buffer_pool()[1] == N * 16
    again = phugoid.eigenvalues("exact", **d)
    assert phugoid.buffer_pool()[1] == 0
    np.testing.assert_array_equal(again, first)


def test_fresh_and_reused_outputs_of_a_streamed_size_agree(pool) -> None:
    # 2x10^5 points: 19.2 MB of vectors, above the size from which a reused or caller's output is written
    # with streaming stores; a fresh output is mapped chunk by chunk ahead of its writes and written through
    # the cache. Every path must give the same bits, with one thread and with two.
    n = 200_000
    d = generated_airplanes(n, seed=20)
    for threads in (1, 2):
        phugoid.buffer_pool(0)
        phugoid.buffer_pool(256 << 20)
        fresh = phugoid.exact(**d, threads=threads)
        kept = (fresh[0].copy(), fresh[1].copy())
        del fresh
        gc.collect()
        assert phugoid.buffer_pool()[1] == n * 16 + n * 96
        reused = phugoid.exact(**d, threads=threads)
        assert phugoid.buffer_pool()[1] == 0
        out = (np.empty(n, complex), np.empty((n, 6), complex), np.empty(n, np.uint8))
        phugoid.exact(**d, out=out, threads=threads)
        for got in (reused, out):
            np.testing.assert_array_equal(got[0], kept[0])
            np.testing.assert_array_equal(got[1], kept[1])
        del reused
        gc.collect()


def test_large_outputs_start_on_a_cache_line(pool) -> None:
    # The batch streams whole 64-byte lines of eigenvectors straight from its registers only where the
    # output's values start on a line: fresh and reused large outputs both do, and keep their values there
    # (the sensitivities' gradient comes from the same pool).
    d = generated_airplanes(N, seed=14)
    for _ in range(2):
        ev, v = phugoid.exact(**d)
        g = phugoid.sensitivities(**d)
        for a in (ev, v, g):
            assert a.ctypes.data % 64 == 0
        np.testing.assert_array_equal(v, phugoid.exact(**d, threads=1)[1])
        del ev, v, g
        gc.collect()
