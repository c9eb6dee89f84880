"""Read a hex mesh, compute its motorcycle complex, and plot its block sizes.

    python examples/python/block_sizes.py part.mesh -o part-blocks.png

Reads the mesh with meshio (any hex mesh meshio reads) and hands the arrays
to brushfire; a .hexex parametrization is read by brushfire itself. Draws,
for the MC and the base complex, how many cells each block holds, and the
MC's block dimensions. Needs numpy, meshio and matplotlib; draws without a
display (matplotlib's Agg backend).
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
import numpy as np

import brushfire


def load(path):
    """The input: a parametrization read by brushfire, or a hex mesh through meshio."""
    if path.suffix == ".hexex":
        return brushfire.read(path)
    mesh = meshio.read(path)
    return brushfire.from_hexes(mesh.points, mesh.cells_dict["hexahedron"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", type=pathlib.Path)
    parser.add_argument("-o", "--output", type=pathlib.Path, default=pathlib.Path("block-sizes.png"))
    args = parser.parse_args()

    part = load(args.mesh)
    mc = part.complex(kind="mc")
    bc = part.complex(kind="bc")  # the same run: computed once, with the base complex
    print(f"{args.mesh.name}: {part.cell_count} cells; "
          f"BC {bc.block_count} blocks, MC {mc.block_count} blocks")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for complex_, colour in [(bc, "tab:grey"), (mc, "tab:orange")]:
        sizes = np.sort(complex_.blocks.cell_counts)[::-1]
        left.bar(np.arange(len(sizes)), sizes, color=colour, width=1.0,
                 label=f"{complex_.kind.upper()}: {complex_.block_count} blocks")
    left.set_yscale("log")
    left.set_xlabel("block, largest first")
    left.set_ylabel("cells in the block")
    left.legend()

    dims = np.sort(mc.blocks.dims, axis=1)[:, ::-1]  # longest side first
    order = np.argsort(-dims.prod(axis=1))
    for k, label in enumerate(["longest side", "middle side", "shortest side"]):
        right.plot(dims[order, k], marker="o", linestyle="", label=label)
    right.set_xlabel("MC block, by parametric volume")
    right.set_ylabel("parametric length")
    right.set_yscale("log")
    right.legend()
    fig.suptitle(f"Block sizes of {args.mesh.name}")
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
