"""The Python bindings against the command-line tool, on generated models,
shipped and development inputs, arrays in every form, and every error."""

import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time
from fractions import Fraction

import meshio
import numpy as np
import pytest

import brushfire
from conftest import REPO

DATA = REPO / "crates" / "brushfire" / "data"

# The statistics that must agree between two runs of the same input (not
# times, memory or the input's name).
COUNTS = ["blocks", "walls", "arcs", "t_arcs", "singular_arcs", "nodes", "torus_splits",
          "facets_tagged", "cells", "vertices", "singular_edges", "tets_after_trace"]


def counts(stats):
    return {k: stats.get(k) for k in COUNTS}


def cli_stats(cli, tmp_path, path, *options):
    out = tmp_path / (pathlib.Path(path).stem + ".json")
    cli("complex", path, "--json", out, *options)
    return json.loads(out.read_text())


def assert_valid(complex_):
    assert complex_.validate() == []
    block = complex_.block_of_cell
    assert block.dtype == np.int64 and block.shape == (len(complex_.cells),)
    assert block.min() == 0 and block.max() == complex_.block_count - 1
    blocks = complex_.blocks
    assert len(blocks) == complex_.block_count
    assert blocks.dims.shape == (complex_.block_count, 3) and (blocks.dims > 0).all()
    assert blocks.cell_counts.sum() == len(block)
    for b, cells in enumerate(blocks.cells):
        assert (block[cells] == b).all() and len(cells) == blocks.cell_counts[b]
    for exact, approx in zip(blocks.dims_exact, blocks.dims):
        assert np.allclose([float(Fraction(x)) for x in exact], approx)


def test_demo_models_match_the_demo(cli, tmp_path):
    cli("demo", tmp_path / "demo")
    for name in ["bracket", "wedges-5", "torus-12-1"]:
        expected = json.loads((tmp_path / "demo" / f"{name}.stats.json").read_text())
        model = brushfire.demo_model(name)
        assert not model.is_parametrization
        bc = model.complex(kind="bc")
        assert counts(bc.stats) == counts(expected), name
        for kind in ["mc", "mc_plus", "raw", "bc", "bc_reduced"]:
            c = model.complex(kind=kind)
            assert c.kind == kind
            assert c.block_count == expected["blocks"][kind]
            assert_valid(c)


def test_demo_parametrization_matches_the_cli(cli, tmp_path):
    cli("demo", tmp_path / "demo")
    expected = cli_stats(cli, tmp_path, tmp_path / "demo" / "wedges-5-tets.hexex")
    model = brushfire.demo_model("wedges-5", parametrization=True)
    assert model.is_parametrization and model.cell_count == 960
    mc = model.complex()
    assert counts(mc.stats) == counts(expected)
    assert (mc.stats["blocks"]["raw"], mc.stats["blocks"]["mc_plus"], mc.block_count) == (5, 5, 3)
    assert mc.cells.shape[1] == 4 and len(mc.cells) == expected["tets_after_trace"]
    assert_valid(mc)


def test_dev_hex_mesh_through_meshio_matches_the_cli(cli, dev_file, tmp_path):
    path = dev_file("hex/hexalab-twins/2012_li_srf/fandisk.mesh")
    mesh = meshio.read(path)
    hexes = mesh.cells_dict["hexahedron"]
    part = brushfire.from_hexes(mesh.points, hexes)
    assert part.name == "<memory>" and part.cell_count == len(hexes) == 357
    expected = cli_stats(cli, tmp_path, path, "--base-complex")
    bc = part.complex(kind="bc")
    assert counts(bc.stats) == counts(expected)
    for kind in ["mc", "mc_plus", "raw", "bc", "bc_reduced"]:
        c = part.complex(kind=kind)
        assert c.block_count == expected["blocks"][kind]
        assert_valid(c)
        assert_structure(c)
    # The same from the file, read by brushfire.
    assert counts(brushfire.read(path).complex(kind="bc").stats) == counts(expected)


def boundary_facet_count(cells):
    """Facets of a hex mesh in only one cell, from its (m, 8) cells."""
    local = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    faces = np.sort(cells[:, local].reshape(-1, 4), axis=1)
    _, seen = np.unique(faces, axis=0, return_counts=True)
    return int((seen == 1).sum())


def assert_structure(c):
    nodes, arcs, walls = c.nodes, c.arcs, c.walls
    assert (len(nodes), len(arcs), len(walls)) == (c.node_count, c.arc_count, c.wall_count)
    assert np.array_equal(nodes.positions, c.points[nodes.vertices])
    for a, (first, last) in enumerate(arcs.nodes):
        line = arcs.polylines[a]
        assert line.shape[1] == 3 and len(line) == len(arcs.vertices[a]) >= 2
        assert np.array_equal(line, c.points[arcs.vertices[a]])
        assert np.array_equal(line[0], nodes.positions[first])
        assert np.array_equal(line[-1], nodes.positions[last])
        assert a in nodes.arcs[first] and a in nodes.arcs[last]
    block = c.block_of_cell
    for w in range(len(walls)):
        faces = walls.faces[w]
        assert faces.shape == (len(walls.facets[w]), {8: 4, 4: 3}[c.cells.shape[1]])
        assert faces.max() < len(c.points)
        sides = walls.blocks[w]
        assert (sides[1] == -1) == walls.boundary[w] and 0 <= sides[0] < c.block_count
        for a in walls.arcs[w]:
            assert w in arcs.walls[a]
    assert (walls.areas > 0).all() and (arcs.lengths > 0).all()
    s = c.structure
    assert len(s["blocks"]) == c.block_count and s["schema_version"] >= 1
    for b, info in enumerate(s["blocks"]):
        assert np.array_equal(np.array(info["cells"]), c.blocks.cells[b])
        assert info["dims"] == c.blocks.dims_exact[b]
    return nodes, arcs, walls


def test_nodes_arcs_and_walls():
    part = brushfire.read(DATA / "wedges-5.mesh")
    raw = part.complex(kind="raw")
    nodes, arcs, walls = assert_structure(raw)
    # The five wedges meet at one inner singular arc of valence 5, with 5 walls around it.
    inner = np.flatnonzero(arcs.singular & ~arcs.boundary)
    assert len(inner) == 1 and arcs.valence[inner[0]] == 5 and len(arcs.walls[inner[0]]) == 5
    # The boundary walls' facets are the mesh's boundary facets, each once.
    on_boundary = sum(len(walls.faces[w]) for w in np.flatnonzero(walls.boundary))
    assert on_boundary == boundary_facet_count(raw.cells)
    mc = part.complex()
    assert_structure(mc)
    assert (mc.node_count, mc.arc_count, mc.wall_count) == (
        mc.stats["nodes"], mc.stats["arcs"], mc.stats["walls"])
    assert_structure(brushfire.read(DATA / "wedges-5.hexex").complex())


def test_dev_parametrization_matches_the_cli(cli, dev_file, tmp_path):
    path = dev_file("param/mc3d-samples/hex-me/s01c_cube.hexex")
    expected = cli_stats(cli, tmp_path, path)
    mc = brushfire.read(path).complex()
    assert counts(mc.stats) == counts(expected)
    assert_valid(mc)


def read_hexex(path):
    """The vertices, tets and exact parameter texts of a .hexex file."""
    tokens = pathlib.Path(path).read_text().split()
    n = int(tokens[0])
    points = np.array(tokens[1:1 + 3 * n], dtype=float).reshape(n, 3)
    m = int(tokens[1 + 3 * n])
    rows = np.array(tokens[2 + 3 * n:2 + 3 * n + 16 * m], dtype=object).reshape(m, 16)
    return points, rows[:, :4].astype(np.int64), rows[:, 4:].reshape(m, 4, 3)


def test_parametrization_from_arrays_in_every_form():
    path = DATA / "wedges-5.hexex"
    expected = counts(brushfire.read(path).complex().stats)
    points, tets, text = read_hexex(path)
    fractions = np.vectorize(Fraction, otypes=[object])(text)
    pairs = np.stack([np.vectorize(lambda f: f.numerator)(fractions),
                      np.vectorize(lambda f: f.denominator)(fractions)], axis=-1)
    forms = {
        "float64": fractions.astype(float),
        "texts": text,
        "nested lists of texts": text.tolist(),
        "Fractions": fractions,
        "pairs": pairs.astype(np.int64),
    }
    for form, params in forms.items():
        part = brushfire.from_parametrization(points, tets, params)
        assert part.is_parametrization and part.sanitized is None, form
        assert counts(part.complex().stats) == expected, form


def test_unit_cube_of_six_tets():
    corner = lambda b: [b & 1, (b >> 1) & 1, (b >> 2) & 1]
    points = np.array([corner(b) for b in range(8)], dtype=float)
    tets = np.array([[0, 1, 3, 7], [0, 3, 2, 7], [0, 2, 6, 7], [0, 6, 4, 7], [0, 4, 5, 7],
                     [0, 5, 1, 7]])
    params = points[tets] * 3  # a chart three units wide
    mc = brushfire.from_parametrization(points, tets, params).complex()
    assert mc.block_count == 1
    assert mc.blocks.dims_exact == [["3", "3", "3"]]
    assert_valid(mc)


def test_to_meshio_round_trip_through_vtu(tmp_path):
    part = brushfire.read(DATA / "wedges-5.mesh")
    mc = part.complex()
    mesh = mc.to_meshio()
    out = tmp_path / "wedges-mc.vtu"
    meshio.write(out, mesh)
    back = meshio.read(out)
    assert np.array_equal(back.cell_data["block"][0], mc.block_of_cell)
    again = brushfire.from_hexes(back.points, back.cells_dict["hexahedron"]).complex()
    assert counts(again.stats) == counts(mc.stats)
    assert np.array_equal(again.block_of_cell, mc.block_of_cell)
    # A parametrization's complex lives on its refined tets.
    tets = brushfire.read(DATA / "wedges-5.hexex").complex().to_meshio()
    assert list(tets.cells_dict) == ["tetra"]


def test_write_and_read_back(tmp_path):
    mc = brushfire.demo_model("bracket").complex()
    mc.write(tmp_path / "bracket-mc.vtu")
    mc.write(tmp_path / "bracket-mc.vtk", explode=0.3)
    written = meshio.read(tmp_path / "bracket-mc.vtu")
    assert "hexahedron" in written.cells_dict
    assert (tmp_path / "bracket-mc.vtk").stat().st_size > 0
    param = brushfire.read(DATA / "wedges-5.hexex").complex()
    param.write(tmp_path / "wedges-mc.hexex")
    assert brushfire.read(tmp_path / "wedges-mc.hexex").complex().block_count == 3


def test_hexmesh_matches_the_cli(cli, tmp_path):
    path = DATA / "wedges-5.hexex"
    out, stats = tmp_path / "hexes.vtu", tmp_path / "hexes.json"
    cli("hexmesh", path, "-o", out, "--coarsest", "--json", stats)
    expected = json.loads(stats.read_text())["hexmesh"]
    made = brushfire.hexmesh(path, coarsest=True)
    assert made.stats["hexes"] == expected["hexes"] == len(made.hexes) == 5
    assert made.stats["vertices"] == expected["vertices"] == len(made.points)
    assert made.block.shape == (5,) and made.grid.shape == (5, 3)
    assert made.singular.dtype == bool and made.singular.any()
    mesh = made.to_meshio()
    meshio.write(tmp_path / "again.vtu", mesh)
    made.write(tmp_path / "hexes.mesh")
    assert brushfire.read(tmp_path / "hexes.mesh").cell_count == 5
    scaled = brushfire.hexmesh(brushfire.read(path), scale=0.5)
    assert scaled.stats["scale"] == 0.5
    with pytest.raises(ValueError):
        brushfire.hexmesh(path, scale=2, coarsest=True)


def test_sanitize(cli, tmp_path):
    cli("demo", tmp_path / "demo")
    noisy = tmp_path / "demo" / "wedges-5-noisy.hexex"
    with pytest.raises(brushfire.InputError) as caught:
        brushfire.read(noisy, sanitize="never")
    assert caught.value.kind == "NotSeamless" and caught.value.file == str(noisy)
    clean = brushfire.sanitize(noisy)
    assert 0 < clean.report["max_change"] < 1e-6
    assert clean.params.shape == (960, 4, 3) and len(clean.params_exact) == 960
    assert counts(clean.to_input().complex().stats)["blocks"]["mc"] == 3
    clean.write(tmp_path / "clean.hexex")
    exact = brushfire.read(tmp_path / "clean.hexex", sanitize="never")
    assert exact.sanitized is None
    again = brushfire.sanitize(clean.points, clean.tets, clean.params_exact)
    assert again.report["max_change"] <= clean.report["max_change"]
    auto = brushfire.read(noisy)
    assert auto.sanitized is not None and auto.complex().block_count == 3


# Every error class.

def test_syntax_error_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.mesh"
    bad.write_text("MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 zero 0\n")
    with pytest.raises(brushfire.InputError) as caught:
        brushfire.read(bad)
    e = caught.value
    assert (e.file, e.line, e.element, e.kind) == (str(bad), 5, None, "Syntax")
    assert "line 5" in str(e) and isinstance(e, brushfire.BrushfireError)


def test_index_out_of_range_names_the_cell():
    points = np.zeros((8, 3))
    hexes = np.array([[0, 1, 2, 3, 4, 5, 6, 7], [0, 1, 2, 3, 4, 5, 6, 8]])
    with pytest.raises(brushfire.InputError) as caught:
        brushfire.from_hexes(points, hexes)
    assert caught.value.element == ("cell", 1) and caught.value.kind == "IndexOutOfRange"
    with pytest.raises(brushfire.InputError):
        brushfire.from_hexes(points, -hexes)


def test_invalid_mesh_is_an_input_error():
    part = brushfire.read(DATA / "wedges-5.mesh")
    mesh = part.complex().to_meshio()
    hexes = mesh.cells_dict["hexahedron"].copy()
    hexes[3, 1] = hexes[3, 0]  # a degenerate hex
    with pytest.raises(brushfire.InputError) as caught:
        brushfire.from_hexes(mesh.points, hexes)
    assert caught.value.file == "<memory>"


def test_dev_negative_parametrizations(dev_file):
    for name in ["minimal_invalid_charts", "minimal_missing_tets", "minimal_missing_uvw"]:
        with pytest.raises(brushfire.InputError) as caught:
            brushfire.read(dev_file(f"param/negative/{name}.hexex"))
        assert caught.value.file.endswith(f"{name}.hexex"), name


def test_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        brushfire.read(tmp_path / "nothing.mesh")
    with pytest.raises(FileNotFoundError):
        brushfire.read(DATA / "wedges-5.mesh").complex().write(tmp_path / "no" / "such.vtu")


def test_limits_are_limit_errors():
    with pytest.raises(brushfire.LimitError):
        brushfire.hexmesh(brushfire.demo_model("bracket"), scale=4, max_hexes=100)
    with pytest.raises(brushfire.LimitError):
        brushfire.read(DATA / "wedges-5.hexex").complex(max_tets=100)


def test_a_panic_is_an_internal_error():
    with pytest.raises(brushfire.InternalError) as caught:
        brushfire._brushfire._panic_inside_guard()
    assert "raised on purpose" in str(caught.value) and caught.value.stage == "panic"
    assert brushfire.demo_model("torus-12-1").complex().block_count == 1  # still usable


def test_usage_errors_are_value_errors():
    part = brushfire.read(DATA / "wedges-5.mesh")
    with pytest.raises(ValueError):
        part.complex(kind="mcplus")
    with pytest.raises(ValueError):
        brushfire.from_hexes(np.zeros((8, 2)), np.zeros((1, 8), dtype=int))
    with pytest.raises(ValueError):
        brushfire.from_hexes(np.zeros((8, 3)), np.zeros((1, 8)))
    with pytest.raises(ValueError):
        brushfire.read(DATA / "wedges-5.hexex", sanitize="sometimes")
    with pytest.raises(ValueError):
        brushfire.from_parametrization(np.zeros((4, 3)), [[0, 1, 2, 3]], [[["a"] * 3] * 4])


# The GIL and Ctrl-C.

def test_the_gil_is_released_during_a_run():
    model = brushfire.demo_model("bracket")
    done = threading.Event()

    def work():
        model.complex(kind="bc")
        brushfire.hexmesh(model, coarsest=True)
        done.set()

    worker = threading.Thread(target=work)
    ticks = 0
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    # Holding the GIL, the library would let this thread run once or twice
    # at most (between the worker's Python steps); released, it runs on.
    assert ticks >= 8


@pytest.mark.skipif(sys.platform == "win32", reason="SIGALRM")
def test_an_interrupt_lands_after_the_stage():
    def interrupt(signum, frame):
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, interrupt)
    try:
        # The two calls take 10-20 ms: the alarm comes early in them.
        signal.setitimer(signal.ITIMER_REAL, 0.001)
        with pytest.raises(KeyboardInterrupt):
            brushfire.hexmesh(brushfire.demo_model("bracket"), coarsest=True)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert brushfire.demo_model("torus-12-1").complex().block_count == 1


# The README's example and the example program.

def readme_example():
    text = (REPO / "README.md").read_text()
    section = text.split("\n## Python\n", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_example_runs_verbatim(tmp_path, monkeypatch, capsys):
    code = readme_example()
    assert len(code.strip().splitlines()) <= 10
    (tmp_path / "crates").symlink_to(REPO / "crates")
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    assert (tmp_path / "wedges-mc.vtu").is_file()
    assert "3 blocks" in capsys.readouterr().out


def test_example_plots_block_sizes(dev_file, tmp_path):
    mesh = dev_file("hex/hexalab-twins/2012_li_srf/fandisk.mesh")
    script = REPO / "examples" / "python" / "block_sizes.py"
    picture = tmp_path / "sizes.png"
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MPLBACKEND")}
    done = subprocess.run([sys.executable, str(script), str(mesh), "-o", str(picture)],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "blocks" in done.stdout


def test_the_stubs_name_what_exists():
    import ast

    stubs = pathlib.Path(brushfire.__file__).with_name("_brushfire.pyi")
    tree = ast.parse(stubs.read_text())
    native = brushfire._brushfire
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            assert hasattr(native, node.name), node.name
        if isinstance(node, ast.ClassDef) and not node.name.endswith("Error"):
            cls = getattr(native, node.name)
            for item in node.body:
                name = getattr(item, "name", None) or getattr(getattr(item, "target", None), "id", None)
                if name:
                    assert hasattr(cls, name), f"{node.name}.{name}"
    for name in brushfire.__all__:
        assert hasattr(brushfire, name), name
