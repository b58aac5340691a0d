# SPDX-License-Identifier: Apache-2.0
"""Fixtures of the libfloor_rt tests: the office sample compiled by mapcompiler and a walk through
it simulated by floor-localize, once per session, in pytest's temporary directory. ctest passes
the tools' paths (tests/python/CMakeLists.txt)."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ["FLOOR_SOURCE_DIR"])
MAPCOMPILER = os.environ["FLOOR_MAPCOMPILER"]
FLOOR_LOCALIZE = os.environ["FLOOR_LOCALIZE"]


def run(*args):
    return subprocess.run([str(a) for a in args], check=True, capture_output=True, text=True).stdout


@pytest.fixture(scope="session")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("libfloor_rt")


@pytest.fixture(scope="session")
def office_bundle(work):
    path = work / "office.floorbundle"
    run(MAPCOMPILER, "build", "--grid", "--no-timings", SOURCE_DIR / "samples/office/office.floorplan.json", "-o", path)
    return path


@pytest.fixture(scope="session")
def office_walk(work, office_bundle):
    """A native log of the office waypoint walk (both floors, stairs and the elevator)."""
    path = work / "office-walk.log"
    run(FLOOR_LOCALIZE, "simulate", "--bundle", office_bundle, "--waypoints",
        SOURCE_DIR / "tests/runtime/simulation/office.waypoints", "--seed", 3, "-o", path)
    return path
