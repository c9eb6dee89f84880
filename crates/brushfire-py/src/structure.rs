//! A complex's nodes, arcs and walls (from the library's `Structure`) as
//! numpy arrays and lists of arrays.

use brushfire::{MeshComplex, Structure};
use pyo3::prelude::*;

use crate::arrays::{flat_array, points_array, vector};

/// The nodes of a complex: mesh vertices where arcs meet.
#[pyclass(name = "Nodes", module = "brushfire", frozen)]
pub struct PyNodes {
    /// (k, 3) float64: each node's position.
    #[pyo3(get)]
    positions: Py<PyAny>,
    /// (k,) int64: each node's vertex (an index into the complex's points).
    #[pyo3(get)]
    vertices: Py<PyAny>,
    /// (k,) bool: True where other than 0 or 2 singular edges meet.
    #[pyo3(get)]
    singular: Py<PyAny>,
    /// (k,) bool: True at a feature vertex or on a feature arc.
    #[pyo3(get)]
    feature: Py<PyAny>,
    /// Per node, the arcs that end there.
    #[pyo3(get)]
    arcs: Vec<Vec<usize>>,
}

/// The arcs of a complex: chains of mesh edges where walls meet, node to
/// node.
#[pyclass(name = "Arcs", module = "brushfire", frozen)]
pub struct PyArcs {
    /// Per arc, its polyline: a (p, 3) float64 array of points from its
    /// first node to its second.
    #[pyo3(get)]
    polylines: Vec<Py<PyAny>>,
    /// Per arc, its mesh vertices along it (int64 indices into points).
    #[pyo3(get)]
    vertices: Vec<Py<PyAny>>,
    /// (a, 2) int64: each arc's end nodes (equal for a closed arc).
    #[pyo3(get)]
    nodes: Py<PyAny>,
    /// (a,) float64: each arc's parametric length (see lengths_exact).
    #[pyo3(get)]
    lengths: Py<PyAny>,
    /// Each arc's exact parametric length as text ("3/2").
    #[pyo3(get)]
    lengths_exact: Vec<String>,
    /// (a,) int64: quarter turns of cells around a singular arc (0 for a
    /// regular one).
    #[pyo3(get)]
    valence: Py<PyAny>,
    /// (a,) bool: True for an arc of singular edges.
    #[pyo3(get)]
    singular: Py<PyAny>,
    /// (a,) bool: True on the mesh boundary.
    #[pyo3(get)]
    boundary: Py<PyAny>,
    /// (a,) bool: True for a T-arc (inside a face of a block around it).
    #[pyo3(get)]
    t_arc: Py<PyAny>,
    /// Per arc, the walls around it in cyclic order.
    #[pyo3(get)]
    walls: Vec<Vec<usize>>,
}

/// The walls of a complex, boundary walls included.
#[pyclass(name = "Walls", module = "brushfire", frozen)]
pub struct PyWalls {
    /// Per wall, its facets as polygons: an (f, 4) int64 array (quads of a
    /// hex mesh) or (f, 3) (triangles of tets) of indices into points, each
    /// in cyclic order.
    #[pyo3(get)]
    faces: Vec<Py<PyAny>>,
    /// Per wall, its mesh facet ids.
    #[pyo3(get)]
    facets: Vec<Py<PyAny>>,
    /// (w, 2) int64: the blocks on its two sides (-1 for the second side of
    /// a boundary wall).
    #[pyo3(get)]
    blocks: Py<PyAny>,
    /// (w,) bool: True on the mesh boundary.
    #[pyo3(get)]
    boundary: Py<PyAny>,
    /// (w,) bool: True where it touches a singular arc or node.
    #[pyo3(get)]
    singular: Py<PyAny>,
    /// (w,) bool: True when a torus cut made it.
    #[pyo3(get)]
    torus_cut: Py<PyAny>,
    /// (w,) float64: its parametric area.
    #[pyo3(get)]
    areas: Py<PyAny>,
    /// (w,) float64: the smallest fire distance over its facets.
    #[pyo3(get)]
    distances: Py<PyAny>,
    /// Per wall, the arcs on its boundary.
    #[pyo3(get)]
    arcs: Vec<Vec<usize>>,
}

macro_rules! length {
    ($name:ident, $field:ident) => {
        #[pymethods]
        impl $name {
            fn __len__(&self) -> usize {
                self.$field.len()
            }
        }
    };
}
length!(PyNodes, arcs);
length!(PyArcs, walls);
length!(PyWalls, arcs);

fn ids<T: Copy>(list: &[T], index: impl Fn(T) -> usize) -> Vec<usize> {
    list.iter().map(|&x| index(x)).collect()
}

pub fn nodes(py: Python<'_>, s: &Structure) -> PyResult<PyNodes> {
    let positions: Vec<[f64; 3]> = s.nodes.iter().map(|n| n.position).collect();
    Ok(PyNodes {
        positions: points_array(py, &positions)?.unbind(),
        vertices: vector(py, s.nodes.iter().map(|n| i64::from(n.vertex.0)).collect()).unbind(),
        singular: vector(py, s.nodes.iter().map(|n| n.singular).collect()).unbind(),
        feature: vector(py, s.nodes.iter().map(|n| n.feature).collect()).unbind(),
        arcs: s
            .nodes
            .iter()
            .map(|n| ids(&n.arcs, |a| a.index()))
            .collect(),
    })
}

pub fn arcs(py: Python<'_>, s: &Structure) -> PyResult<PyArcs> {
    let ends: Vec<i64> = s
        .arcs
        .iter()
        .flat_map(|a| a.nodes.map(|n| n.index() as i64))
        .collect();
    Ok(PyArcs {
        polylines: s
            .arcs
            .iter()
            .map(|a| points_array(py, &a.polyline).map(Bound::unbind))
            .collect::<PyResult<_>>()?,
        vertices: s
            .arcs
            .iter()
            .map(|a| vector(py, a.vertices.iter().map(|v| i64::from(v.0)).collect()).unbind())
            .collect(),
        nodes: flat_array(py, ends, 2)?.unbind(),
        lengths: vector(py, s.arcs.iter().map(|a| a.length_f64).collect()).unbind(),
        lengths_exact: s.arcs.iter().map(|a| a.length.to_string()).collect(),
        valence: vector(py, s.arcs.iter().map(|a| i64::from(a.valence)).collect()).unbind(),
        singular: vector(py, s.arcs.iter().map(|a| a.singular).collect()).unbind(),
        boundary: vector(py, s.arcs.iter().map(|a| a.boundary).collect()).unbind(),
        t_arc: vector(py, s.arcs.iter().map(|a| a.t_arc).collect()).unbind(),
        walls: s
            .arcs
            .iter()
            .map(|a| ids(&a.walls, |w| w.index()))
            .collect(),
    })
}

pub fn walls(py: Python<'_>, s: &Structure, complex: &MeshComplex<'_>) -> PyResult<PyWalls> {
    let corners = if s.input.kind == "tet" { 3 } else { 4 };
    let mut faces = Vec::with_capacity(s.walls.len());
    for wall in &s.walls {
        let flat: Vec<i64> = wall
            .facets
            .iter()
            .flat_map(|&f| complex.facet_vertices(f))
            .map(i64::from)
            .collect();
        faces.push(flat_array(py, flat, corners)?.unbind());
    }
    let blocks: Vec<i64> = s
        .walls
        .iter()
        .flat_map(|w| {
            let side = |k: usize| w.sides.get(k).map_or(-1, |s| i64::from(s.block.0));
            [side(0), side(1)]
        })
        .collect();
    Ok(PyWalls {
        faces,
        facets: s
            .walls
            .iter()
            .map(|w| vector(py, w.facets.iter().map(|f| i64::from(f.0)).collect()).unbind())
            .collect(),
        blocks: flat_array(py, blocks, 2)?.unbind(),
        boundary: vector(py, s.walls.iter().map(|w| w.boundary).collect()).unbind(),
        singular: vector(py, s.walls.iter().map(|w| w.singular).collect()).unbind(),
        torus_cut: vector(py, s.walls.iter().map(|w| w.torus_cut).collect()).unbind(),
        areas: vector(py, s.walls.iter().map(|w| w.area_f64).collect()).unbind(),
        distances: vector(py, s.walls.iter().map(|w| w.distance_f64).collect()).unbind(),
        arcs: s
            .walls
            .iter()
            .map(|w| ids(&w.arcs, |a| a.index()))
            .collect(),
    })
}
