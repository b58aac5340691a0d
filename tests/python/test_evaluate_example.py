# SPDX-License-Identifier: Apache-2.0
"""examples/evaluate.py: prints the figures replay() gives and writes the CDF plot."""

import os
import re
import subprocess
import sys

import pytest

import libfloor_rt as rt
from conftest import FLOOR_LOCALIZE, SOURCE_DIR, run


def test_evaluate_replays_logs_and_plots_the_cdf(work, office_bundle, office_walk):
    second = work / "office-walk-7.log"
    run(FLOOR_LOCALIZE, "simulate", "--bundle", office_bundle, "--waypoints",
        SOURCE_DIR / "tests/runtime/simulation/office.waypoints", "--seed", 7, "-o", second)
    plot = work / "cdf.png"
    out = subprocess.run([sys.executable, str(SOURCE_DIR / "examples/evaluate.py"), str(office_bundle), str(office_walk),
                          str(second), "--particles", "500", "-o", str(plot)],
                         check=True, capture_output=True, text=True, env=os.environ).stdout
    expected = rt.replay(rt.Bundle(str(office_bundle)), rt.read_log(str(office_walk)), particles=500)["ground_truth"]
    row = re.search(r"^office-walk\.log +(\d+) +([\d.]+)m", out, re.M)
    assert int(row.group(1)) == expected["points"]
    assert float(row.group(2)) == pytest.approx(expected["median_m"], abs=0.005)
    assert re.search(r"^pooled +\d+ ", out, re.M)
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
