"""Where the tests find the command-line tool and the development data.

BRUSHFIRE_CLI: the `brushfire` binary (default: the repository's
target/release/brushfire). BRUSHFIRE_DATA: the development data; tests that
need it are skipped without it, unless BRUSHFIRE_REQUIRE_DATA=1 (CI), which
makes a missing file or tool a failure.
"""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
REQUIRED = os.environ.get("BRUSHFIRE_REQUIRE_DATA") == "1"


def _missing(what):
    if REQUIRED:
        pytest.fail(f"{what} is missing (BRUSHFIRE_REQUIRE_DATA=1)")
    pytest.skip(f"needs {what}")


@pytest.fixture
def dev_file():
    """The path of a development data file, relative to BRUSHFIRE_DATA."""

    def find(relative):
        root = os.environ.get("BRUSHFIRE_DATA")
        if not root:
            _missing("the development data (set BRUSHFIRE_DATA)")
        path = pathlib.Path(root) / relative
        if not path.is_file():
            _missing(f"the development file {path}")
        return path

    return find


@pytest.fixture
def cli():
    """Run the command-line tool; returns its standard output."""
    tool = pathlib.Path(os.environ.get("BRUSHFIRE_CLI", REPO / "target" / "release" / "brushfire"))
    if not tool.is_file():
        _missing(f"the command-line tool {tool} (cargo build --release)")

    def run(*args, cwd=None):
        done = subprocess.run(
            [str(tool), *map(str, args)], cwd=cwd, capture_output=True, text=True
        )
        assert done.returncode == 0, done.stderr
        return done.stdout

    return run
