"""Scale-out on Dask: the array functions of :mod:`phugoid` over chunked ``dask.array`` grids.

Needs the optional extra: ``pip install "phugoid[dask]"`` (``dask[array,distributed]``).

Each function takes the same keyword arguments as its in-memory counterpart; any of them may be a
``dask.array.Array`` (or anything array-like, or a scalar). The inputs are broadcast, and every block is
evaluated by the in-memory function on one worker with ``threads`` rayon threads (default 1). With
``dask.distributed`` workers of ``threads_per_worker`` threads each, keep ``threads * threads_per_worker`` at
the cores of a worker's machine, so that workers and rayon do not oversubscribe them::

    from dask.distributed import Client, LocalCluster
    import numpy as np, phugoid, phugoid.dask

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None)
    client = Client(cluster)                       # or Client("tcp://scheduler:8786") on a real cluster
    g = phugoid.dask.grid(cm_alpha=np.linspace(-2.0, -0.05, 2000), cm_q=np.linspace(-30, -2, 2000),
                          chunks=500)
    case = phugoid.Case.mechanics_of_flight().inputs
    ev = phugoid.dask.eigenvalues_dimensional("exact", **{**case, **g})   # lazy (2000, 2000) complex128
    damping_ratio = (-ev.real / abs(ev)).compute()

A bad value raises ``ValueError`` at ``compute()``, naming the argument, its value, its index inside the
block and where the block sits in the grid.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

try:
    import dask.array as da
except ImportError as e:  # pragma: no cover - exercised only without the extra
    raise ImportError(
        "phugoid.dask needs Dask: pip install 'phugoid[dask]' (dask[array,distributed])"
    ) from e

import phugoid

__all__ = ["eigenvalues", "eigenvalues_dimensional", "exact", "exact_dimensional", "grid"]


def grid(*, chunks: Any = "auto", **axes: Any) -> dict[str, "da.Array"]:
    """A cartesian grid of the named 1-D axes as broadcastable dask arrays (``indexing="ij"``: the first
    axis varies slowest), chunked by ``chunks`` (per axis, or one value for all).

    ``grid(cm_alpha=a, cm_q=q)`` gives ``{"cm_alpha": (len(a), 1), "cm_q": (1, len(q))}``-shaped arrays that
    broadcast to ``(len(a), len(q))`` without materializing the full grid of each input.
    """
    names = list(axes)
    k = len(names)
    if isinstance(chunks, (list, tuple)):
        if len(chunks) != k:
            raise ValueError(f"chunks = {chunks!r}: expected one chunk size per axis ({k})")
        per_axis = list(chunks)
    else:
        per_axis = [chunks] * k
    out = {}
    for i, name in enumerate(names):
        values = phugoid._convert.as_float_array(name, axes[name])
        if values.ndim != 1:
            raise ValueError(f"{name}: expected a 1-D axis, got shape {values.shape}")
        shape = [1] * k
        shape[i] = values.size
        out[name] = da.from_array(values, chunks=per_axis[i]).reshape(shape)
    return out


def _split(inputs: dict[str, Any]) -> tuple[list[str], list["da.Array"], dict[str, Any]]:
    """Dask and array inputs (broadcast to one shape) apart from scalars and ``None``."""
    names, arrays, fixed = [], [], {}
    for k, v in inputs.items():
        if v is None or np.ndim(v) == 0 and not isinstance(v, da.Array):
            fixed[k] = v
        else:
            names.append(k)
            arrays.append(da.asarray(v))
    if arrays:
        try:
            arrays = list(da.broadcast_arrays(*arrays))
        except ValueError as e:
            shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
            raise ValueError(f"shapes do not broadcast: {shapes} ({e})") from None
    return names, arrays, fixed


def _where(block_info: Any) -> str:
    loc = (block_info or {}).get(None, {}).get("array-location")
    if not loc:
        return "in a block"
    return "in the block at [" + ", ".join(f"{a}:{b}" for a, b in loc) + "]"


def _block(*blocks: np.ndarray, fn: Callable[..., Any], names: list[str], fixed: dict[str, Any],
           stack: bool, block_info: Any = None) -> np.ndarray:
    kw = dict(fixed)
    kw.update(zip(names, blocks))
    try:
        out = fn(**kw)
    except ValueError as e:
        raise ValueError(f"{e} ({_where(block_info)} of the grid)") from None
    if stack:
        ev, vec = out
        return np.concatenate([np.asarray(ev)[..., None], vec], axis=-1)
    return np.asarray(out)


def _map(fn: Callable[..., Any], inputs: dict[str, Any], stack: bool) -> Any:
    names, arrays, fixed = _split(inputs)
    if not arrays:
        # Nothing to distribute: one point.
        return da.from_array(np.atleast_1d(_block(fn=fn, names=[], fixed=fixed, stack=stack)))
    ref = arrays[0]
    if stack:
        return da.map_blocks(
            _block, *arrays, fn=fn, names=names, fixed=fixed, stack=True, dtype=np.complex128,
            new_axis=ref.ndim, chunks=ref.chunks + ((7,),), meta=np.empty((0,) * (ref.ndim + 1), np.complex128),
        )
    return da.map_blocks(
        _block, *arrays, fn=fn, names=names, fixed=fixed, stack=False, dtype=np.complex128,
        meta=np.empty((0,) * ref.ndim, np.complex128),
    )


def _exact_pair(stacked: "da.Array") -> tuple["da.Array", "da.Array"]:
    return stacked[..., 0], stacked[..., 1:]


class _Call:
    """A picklable partial of an in-memory phugoid function (sent to the workers)."""

    def __init__(self, name: str, *args: Any, **kwargs: Any) -> None:
        self.name, self.args, self.kwargs = name, args, kwargs

    def __call__(self, **inputs: Any) -> Any:
        return getattr(phugoid, self.name)(*self.args, **self.kwargs, **inputs)


def eigenvalues(method: str, *, threads: int | None = 1, per_second: bool = False, **inputs: Any) -> "da.Array":
    """:func:`phugoid.eigenvalues` over dask arrays: the phugoid eigenvalue by ``method`` (complex128, per
    unit tau or 1/s with ``per_second``; NaN+NaNj where the method does not apply or the mode is not
    oscillatory), lazily, block by block with ``threads`` rayon threads per block."""
    return _map(_Call("eigenvalues", method, threads=threads, per_second=per_second), inputs, stack=False)


def eigenvalues_dimensional(
    method: str, *, threads: int | None = 1, per_second: bool = False, **inputs: Any
) -> "da.Array":
    """:func:`phugoid.eigenvalues_dimensional` over dask arrays (dimensional SI inputs, Eq. 4)."""
    inputs.setdefault("gravity", phugoid.STANDARD_GRAVITY)
    return _map(
        _Call("eigenvalues_dimensional", method, threads=threads, per_second=per_second), inputs, stack=False
    )


def exact(*, threads: int | None = 1, mode: str = "phugoid", per_second: bool = False, **inputs: Any
          ) -> tuple["da.Array", "da.Array"]:
    """:func:`phugoid.exact` over dask arrays: ``(eigenvalues, eigenvectors)``, the vectors ``(..., 6)`` in
    the order v, alpha, q, xi, zeta, theta (unit 2-norm, Delta zeta real > 0). Both come from one
    evaluation per block; compute them together (``dask.compute(ev, vec)``)."""
    call = _Call("exact", threads=threads, mode=mode, per_second=per_second)
    return _exact_pair(_map(call, inputs, stack=True))


def exact_dimensional(*, threads: int | None = 1, mode: str = "phugoid", per_second: bool = False,
                      **inputs: Any) -> tuple["da.Array", "da.Array"]:
    """:func:`phugoid.exact_dimensional` over dask arrays (dimensional SI inputs, Eq. 4)."""
    inputs.setdefault("gravity", phugoid.STANDARD_GRAVITY)
    call = _Call("exact_dimensional", threads=threads, mode=mode, per_second=per_second)
    return _exact_pair(_map(call, inputs, stack=True))
