"""``phugoid.plot``: eigenvalues against a parameter with matplotlib (an optional extra)."""

from __future__ import annotations

from typing import Any

import numpy as np


def plot(data: Any, x: Any = None, *, methods: Any = None, xlabel: str | None = None,
         title: str | None = None, path: Any = None) -> Any:
    """See :func:`phugoid.plot`."""
    try:
        import matplotlib

        if path is not None:
            matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise ImportError("phugoid.plot needs matplotlib: pip install 'phugoid[plot]'") from e
    from . import EQUATIONS
    from ._sweep import SweepResult

    if isinstance(data, SweepResult):
        if len(data.parameters) != 1:
            raise ValueError(f"plot() draws a one-axis sweep; this one has axes {data.parameters}")
        p = data.parameters[0]
        x = data[p]
        xlabel = xlabel or f"{p} [{data.units.get(p, '-')}]"
        title = title or data.title
        names = [c[: -len("_re")] for c in data if c.endswith("_re") and not c.endswith("_dominant_re")]
        lines = {m: data[f"{m}_re"] + 1j * data[f"{m}_im"] for m in names}
        log = bool(np.all(x > 0) or np.all(x < 0)) and abs(np.log(abs(x[-1] / x[0]))) > np.log(20)
    else:
        if x is None:
            raise ValueError("plot(dict_of_eigenvalues, x): give the parameter values x")
        x = np.asarray(x, dtype=float)
        lines = {str(k): np.asarray(v, dtype=np.complex128) for k, v in dict(data).items()}
        for k, v in lines.items():
            if v.shape != x.shape:
                raise ValueError(f"{k}: shape {v.shape} does not match x {x.shape}")
        log = False
    if methods is not None:
        lines = {m: lines[m] for m in methods if m in lines}
    fig, (ax_re, ax_im) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for m, v in lines.items():
        label = f"{m} ({EQUATIONS.get(m, '')})" if m in EQUATIONS else m
        style = dict(color="black", lw=2) if m == "exact" else dict(lw=1.2, ls="--")
        ax_re.plot(x, v.real, label=label, **style)
        ax_im.plot(x, v.imag, label=label, **style)
    ax_re.set_ylabel("Re(lambda) per unit tau (damping < 0)")
    ax_im.set_ylabel("Im(lambda) per unit tau (frequency)")
    ax_im.set_xlabel(xlabel or "parameter")
    if log:
        if np.all(x > 0):
            ax_im.set_xscale("log")
        else:
            # Negative values (C_M,alpha, C_M,q): logarithmic in |x| down to the smallest magnitude swept.
            ax_im.set_xscale("symlog", linthresh=float(np.min(np.abs(x))))
    ax_re.axhline(0.0, color="grey", lw=0.5)
    ax_re.legend(fontsize="small")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.tight_layout()
    if path is not None:
        fig.savefig(path)
    return fig
