"""Shared fixtures of the Python module's tests (run by CTest: see
tests/CMakeLists.txt; PYTHONPATH holds the build tree's module and
POURPACK_CLI names the `pourpack` program)."""

import importlib
import os
import shutil

import pytest


def need(module):
    """Imports an optional package (scipy, networkx, matplotlib). Missing, the
    test is skipped, but under CI=true it fails: a CI run must run them all."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        message = f"{module} is not installed ({e}); Debian: apt-get install python3-{module}"
        if os.environ.get("CI") == "true":
            pytest.fail("CI=true: " + message, pytrace=False)
        pytest.skip(message)


@pytest.fixture(scope="session")
def cli():
    """The path of the `pourpack` program that the tests compare with."""
    path = os.environ.get("POURPACK_CLI") or shutil.which("pourpack")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("POURPACK_CLI must name the built `pourpack` program (CTest sets it)", pytrace=False)
    return path
