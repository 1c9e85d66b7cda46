"""Shared fixtures of the Python tests.

ctest runs them with PYTHONPATH set to the build tree's package folder, MMGKIT_BINARY to the
command line (build/apps/mmgkit) and MMGKIT_SHARED_DIR to the shared data (../shared beside the
clone); run by hand, set them the same way (docs/python.md).
"""

import json
import os
import subprocess

import pytest

import mmgkit

SOURCE_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def cli():
    """Runs the command line with the given arguments; returns its standard output."""
    binary = os.environ.get("MMGKIT_BINARY")
    if not binary or not os.access(binary, os.X_OK):
        pytest.skip("MMGKIT_BINARY (the mmgkit command line) is not set; ctest sets it")

    def run(*args):
        done = subprocess.run([binary, *args], capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        return done.stdout

    run.json = lambda *args: json.loads(run(*args, "--json", "-"))
    return run


@pytest.fixture(scope="session")
def shared_dir():
    """The shared benchmark data; the test is skipped, saying why, when they are absent."""
    d = os.environ.get("MMGKIT_SHARED_DIR", os.path.join(SOURCE_DIR, "..", "shared"))
    if not os.path.isdir(os.path.join(d, "data")):
        pytest.skip("the shared data are not at %s (tests that read them are skipped; CI has "
                    "them beside the clone)" % d)
    return d


@pytest.fixture(scope="session")
def kvlcc2():
    return mmgkit.load_ship("kvlcc2")
