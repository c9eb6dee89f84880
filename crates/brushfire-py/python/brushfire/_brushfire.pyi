"""Type stubs of the native module (the classes `brushfire` re-exports)."""

import os
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
Kind = Literal["mc", "mc_plus", "raw", "bc", "bc_reduced"]
SanitizeWhen = Literal["auto", "always", "never"]

class BrushfireError(Exception):
    """Any error brushfire raises of its own (input, internal, limit)."""

class InputError(BrushfireError):
    """The input is malformed or is not a valid mesh."""

    file: str
    """The file ("<memory>" for arrays)."""
    line: Optional[int]
    """The 1-based line, when the problem is at one."""
    element: Optional[Tuple[str, int]]
    """The element ("cell", "vertex", "edge", "facet") and its 0-based index, when at one."""
    kind: str
    """What is wrong: "Syntax", "Truncated", "IndexOutOfRange", "NonManifoldEdge", "NotSeamless", …"""

class InternalError(BrushfireError):
    """A broken invariant or a panic inside brushfire: a bug, please report it."""

    stage: str
    """The stage that found it ("panic" for a panic)."""
    file: Optional[str]
    """The input, when known."""

class LimitError(BrushfireError):
    """A size limit was reached (max_tets, max_hexes)."""

class Blocks:
    """The blocks of a complex."""

    dims: npt.NDArray[np.float64]
    """(k, 3): each block's extent along u, v, w (the nearest doubles)."""
    dims_exact: List[List[str]]
    """Each block's extent as exact numbers ("3/2")."""
    cell_counts: npt.NDArray[np.int64]
    """(k,): each block's number of cells."""
    cells: List[npt.NDArray[np.int64]]
    """Each block's cells, ascending indices into the complex's cells."""
    def __len__(self) -> int: ...

class Nodes:
    """The nodes of a complex: mesh vertices where arcs meet."""

    positions: npt.NDArray[np.float64]
    """(k, 3)."""
    vertices: npt.NDArray[np.int64]
    """(k,): indices into the complex's points."""
    singular: npt.NDArray[np.bool_]
    feature: npt.NDArray[np.bool_]
    arcs: List[List[int]]
    """Per node, the arcs that end there."""
    def __len__(self) -> int: ...

class Arcs:
    """The arcs of a complex: chains of mesh edges where walls meet."""

    polylines: List[npt.NDArray[np.float64]]
    """Per arc, a (p, 3) polyline from its first node to its second."""
    vertices: List[npt.NDArray[np.int64]]
    nodes: npt.NDArray[np.int64]
    """(a, 2): end nodes (equal for a closed arc)."""
    lengths: npt.NDArray[np.float64]
    lengths_exact: List[str]
    valence: npt.NDArray[np.int64]
    """Quarter turns of cells around a singular arc; 0 for a regular one."""
    singular: npt.NDArray[np.bool_]
    boundary: npt.NDArray[np.bool_]
    t_arc: npt.NDArray[np.bool_]
    walls: List[List[int]]
    """Per arc, the walls around it in cyclic order."""
    def __len__(self) -> int: ...

class Walls:
    """The walls of a complex, boundary walls included."""

    faces: List[npt.NDArray[np.int64]]
    """Per wall, (f, 4) quads or (f, 3) triangles over the complex's points."""
    facets: List[npt.NDArray[np.int64]]
    blocks: npt.NDArray[np.int64]
    """(w, 2): the blocks on its sides; -1 for a boundary wall's missing side."""
    boundary: npt.NDArray[np.bool_]
    singular: npt.NDArray[np.bool_]
    torus_cut: npt.NDArray[np.bool_]
    areas: npt.NDArray[np.float64]
    distances: npt.NDArray[np.float64]
    arcs: List[List[int]]
    def __len__(self) -> int: ...

class Complex:
    """One complex of an input, with the mesh it lives on."""

    kind: Kind
    block_count: int
    wall_count: int
    arc_count: int
    node_count: int
    block_of_cell: npt.NDArray[np.int64]
    """(m,): the block of each cell of `cells`."""
    blocks: Blocks
    nodes: Nodes
    arcs: Arcs
    walls: Walls
    structure: Dict[str, Any]
    """The library's Structure as a dict (nodes, arcs, walls, blocks with charts and neighbours)."""
    points: npt.NDArray[np.float64]
    """(n, 3): vertex positions of the mesh it lives on."""
    cells: npt.NDArray[np.int64]
    """(m, 8) hexes in VTK order, or (m, 4) tets (a parametrization's, refined)."""
    stats: Dict[str, Any]
    """The run's statistics, as `brushfire complex --json` writes them."""
    def validate(self) -> List[str]:
        """The validator's violations on this complex (empty when valid)."""
    def to_meshio(self) -> Any:
        """A meshio.Mesh of the mesh it lives on, with the cell data "block"."""
    def write(self, path: PathLike, explode: Optional[float] = None, float: bool = False) -> None:
        """Write to .vtu, .vtk, .mesh, or .hexex (a parametrization's, with its walls)."""

class Input:
    """A checked input: a hex mesh or an exactly seamless parametrization."""

    name: str
    is_parametrization: bool
    cell_count: int
    vertex_count: int
    singular_edge_count: int
    notes: List[str]
    sanitized: Optional[Dict[str, float]]
    """What sanitizing did, when it ran."""
    def complex(
        self,
        kind: Kind = "mc",
        validate: bool = True,
        split_self_adjacent: bool = False,
        max_tets: int = 4_000_000,
    ) -> Complex:
        """One of its complexes; the pipeline runs once per set of options."""

class Parametrization:
    """A tet mesh with a parametrization, as data (not yet checked)."""

    points: npt.NDArray[np.float64]
    tets: npt.NDArray[np.int64]
    params: npt.NDArray[np.float64]
    """(m, 4, 3): the nearest doubles of the exact parameters."""
    params_exact: List[List[List[str]]]
    """(m, 4, 3) exact parameters as text."""
    report: Optional[Dict[str, float]]
    """What sanitizing did: max_change, cut_sheets, align_sheets, core_rank, seconds."""
    def to_input(self) -> Input: ...
    def write(self, path: PathLike, float: bool = False) -> None: ...

class HexMesh:
    """A hex mesh made from a complex."""

    points: npt.NDArray[np.float64]
    hexes: npt.NDArray[np.int64]
    """(m, 8) in VTK order."""
    block: npt.NDArray[np.int64]
    grid: npt.NDArray[np.int64]
    """(m, 3): each hex's lowest corner in its block's grid."""
    singular: npt.NDArray[np.bool_]
    stats: Dict[str, Any]
    def to_meshio(self) -> Any: ...
    def write(self, path: PathLike) -> None:
        """Write to .mesh, .vtk, .vtu or .ovm."""

def read(path: PathLike, sanitize: SanitizeWhen = "auto") -> Input: ...
def demo_model(name: Literal["bracket", "wedges-5", "torus-12-1"], parametrization: bool = False) -> Input: ...
def _from_hexes(points: npt.NDArray[np.float64], hexes: npt.NDArray[np.int64]) -> Input: ...
def _parametrization(
    points: npt.NDArray[np.float64],
    tets: npt.NDArray[np.int64],
    params: Optional[npt.NDArray[np.float64]] = None,
    exact: Optional[List[str]] = None,
    sanitize: SanitizeWhen = "auto",
) -> Parametrization: ...
def _sanitize(source: Union[str, Parametrization]) -> Parametrization: ...
def _hexmesh(input: Input, **options: Any) -> HexMesh: ...
def _panic_inside_guard() -> None: ...
