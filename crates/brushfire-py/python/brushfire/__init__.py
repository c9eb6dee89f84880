"""Brushfire: the 3D motorcycle complex, with numpy arrays in and out.

Read an input (``read``), or make one from arrays (``from_hexes``,
``from_parametrization``); ``Input.complex()`` computes its motorcycle
complex (or base complex) and returns a ``Complex`` with numpy arrays: the
block of every cell, the blocks' dimensions and cells, the nodes, the arcs as
polylines, the walls as polygons, the mesh it lives on,
the statistics, ``to_meshio()`` and ``write()``. ``hexmesh`` makes a hex mesh
from the complex; ``sanitize`` makes a nearly seamless parametrization
exactly seamless.

Errors are exceptions: ``InputError`` (with ``file``, ``line``, ``element``,
``kind``), ``InternalError`` (a bug, also any panic inside the library),
``LimitError``, and ``OSError`` for files that cannot be read or written.
The work runs with the GIL released; Ctrl-C is seen between stages.
"""

from __future__ import annotations

import os
from fractions import Fraction
from typing import Any, Optional, Union

import numpy as np

from ._brushfire import (
    Arcs,
    Blocks,
    BrushfireError,
    Complex,
    HexMesh,
    Input,
    InputError,
    InternalError,
    LimitError,
    Nodes,
    Parametrization,
    Walls,
    __version__,
    demo_model,
    read,
)
from . import _brushfire

__all__ = [
    "Arcs",
    "Blocks",
    "BrushfireError",
    "Complex",
    "HexMesh",
    "Input",
    "InputError",
    "InternalError",
    "LimitError",
    "Nodes",
    "Parametrization",
    "Walls",
    "demo_model",
    "from_hexes",
    "from_parametrization",
    "hexmesh",
    "read",
    "sanitize",
]

PathLike = Union[str, "os.PathLike[str]"]


def _indices(cells: Any, width: int, name: str) -> np.ndarray:
    a = np.asarray(cells)
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"{name} must have shape (m, {width}), not {a.shape}")
    if a.size and not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"{name} must hold integer vertex indices, not {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.int64)


def _points(points: Any) -> np.ndarray:
    a = np.ascontiguousarray(points, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), not {a.shape}")
    return a


def from_hexes(points: Any, hexes: Any) -> Input:
    """A hex mesh from arrays.

    points: (n, 3) float64 vertex positions. hexes: (m, 8) integer vertex
    indices (0-based) in VTK order: 0-3 the bottom face, 4-7 the top, 4
    above 0 (either orientation). Unused vertices are dropped. Raises
    InputError for an index out of range or a mesh that is not valid.
    """
    return _brushfire._from_hexes(_points(points), _indices(hexes, 8, "hexes"))


def _exact_text(params: Any) -> list:
    """Parameters given exactly, as 12 texts per tet: strings ("3/4",
    "0.25", "1e-3"), integers, Fractions, or (numerator, denominator) pairs
    (an extra last axis of 2)."""
    a = np.asarray(params, dtype=object)
    if a.ndim == 4 and a.shape[1:] == (4, 3, 2):
        return [f"{int(n)}/{int(d)}" for n, d in a.reshape(-1, 2)]
    if a.ndim == 3 and a.shape[1:] == (4, 3):
        out = []
        for x in a.reshape(-1):
            if isinstance(x, (float, np.floating)):
                out.append(str(Fraction(float(x))))
            else:
                out.append(str(x))
        return out
    raise ValueError(
        f"params must have shape (m, 4, 3), or (m, 4, 3, 2) for fraction pairs, not {a.shape}"
    )


def _parametrization(points: Any, tets: Any, params: Any, sanitize: str) -> Parametrization:
    points = _points(points)
    tets = _indices(tets, 4, "tets")
    a = params if isinstance(params, np.ndarray) else None
    if a is not None and a.dtype.kind == "f":
        return _brushfire._parametrization(
            points, tets, params=np.ascontiguousarray(a, dtype=np.float64), sanitize=sanitize
        )
    if a is None:
        try:
            a = np.asarray(params)
        except ValueError:
            a = None
    if a is not None and a.dtype.kind == "f" and a.ndim == 3:
        return _brushfire._parametrization(
            points, tets, params=np.ascontiguousarray(a), sanitize=sanitize
        )
    return _brushfire._parametrization(points, tets, exact=_exact_text(params), sanitize=sanitize)


def from_parametrization(points: Any, tets: Any, params: Any, *, sanitize: str = "auto") -> Input:
    """A tet mesh with a seamless parametrization, from arrays.

    points: (n, 3) float64 vertex positions. tets: (m, 4) integer vertex
    indices. params: per tet the u, v, w parameters of its four corners in
    its own chart, (m, 4, 3): float64 (each the exact value of the double),
    or exact values as strings ("3/4", "0.1"), ints or Fractions, or
    (m, 4, 3, 2) integer (numerator, denominator) pairs. A parametrization
    that is not exactly seamless is sanitized first (sanitize="auto"; or
    "always", or "never" to raise InputError instead).
    """
    return _parametrization(points, tets, params, sanitize).to_input()


def sanitize(source: Union[PathLike, Parametrization, None] = None, tets: Any = None,
             params: Any = None, *, points: Any = None) -> Parametrization:
    """Make a nearly seamless parametrization exactly seamless and aligned
    (paper Sec. 6), keeping its rotations, singularities and alignment.

    source: a .hexex path, or a Parametrization; or give points, tets and
    params as arrays (as for from_parametrization). Returns the sanitized
    Parametrization (exact parameters, with its report); .to_input() checks
    it, .write(path) writes it as .hexex.
    """
    if tets is not None or params is not None or points is not None:
        pts = points if points is not None else source
        if pts is None or tets is None or params is None:
            raise ValueError("give points, tets and params together")
        source = _parametrization(pts, tets, params, "never")
    if source is None:
        raise ValueError("give a .hexex path, a Parametrization, or points, tets and params")
    if not isinstance(source, Parametrization):
        source = os.fspath(source)
    return _brushfire._sanitize(source)


def hexmesh(source: Union[Input, PathLike], *, scale: Union[str, float, Fraction, None] = None,
            target_hexes: Optional[int] = None, coarsest: bool = False,
            complex: str = "mc_plus", smooth: int = 0, solver_seconds: float = 60.0,
            max_hexes: int = 20_000_000, max_tets: int = 4_000_000) -> HexMesh:
    """The hex mesh of an input's MC+ (or complex="mc"), as brushfire
    hexmesh makes it (paper Sec. 7.1): integer arc lengths, each block a
    grid of hexes, every check run on the result.

    Sizing, at most one of: scale (1, the default, is the parametrization's
    own unit; a number or exact text such as "1/2"), target_hexes (about
    that many hexes), coarsest=True (as few as the complex allows). smooth
    rounds of smoothing; solver_seconds for the integer program; max_hexes
    raises LimitError before more hexes would be made.
    """
    if not isinstance(source, Input):
        source = read(source)
    if isinstance(scale, float):
        scale = repr(scale)  # the decimal as written: 0.1 is 1/10
    elif scale is not None and not isinstance(scale, str):
        scale = str(Fraction(scale))
    return _brushfire._hexmesh(
        source, scale=scale, target_hexes=target_hexes, coarsest=coarsest,
        complex=complex, smooth=smooth, solver_seconds=solver_seconds,
        max_hexes=max_hexes, max_tets=max_tets,
    )
