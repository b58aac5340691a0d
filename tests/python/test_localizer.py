# SPDX-License-Identifier: Apache-2.0
"""Localizer and replay(): the same run as floor-localize replay (same seed, same figures), events
pushed one by one giving the same track as a whole log, particles as arrays, and every log format."""

import json

import numpy as np
import pytest

import libfloor_rt as rt
from conftest import FLOOR_LOCALIZE, SOURCE_DIR, run


def test_replay_equals_floor_localize_replay(office_bundle, office_walk):
    bundle, log = rt.Bundle(str(office_bundle)), rt.read_log(str(office_walk))
    assert log.format == "native" and log.skipped_lines == 0
    result = rt.replay(bundle, log, particles=1000, seed=5)
    native = json.loads(run(FLOOR_LOCALIZE, "replay", "--bundle", office_bundle, "--log", office_walk,
                            "--particles", 1000, "--seed", 5, "--json"))
    assert result["updates"] == native["updates"]
    figures, expected = result["ground_truth"], native["ground_truth"]
    assert figures["points"] == expected["points"]
    assert figures["points_before_fix"] == expected["points_before_fix"] > 0  # the office walk scans 2 s in
    # The tool prints 3 decimals (4 for the rates).
    for key in ("median_m", "p75_m", "p90_m", "mean_m", "max_m"):
        assert round(figures[key], 3) == pytest.approx(expected[key], abs=1e-9), key
    for key in ("floor_hit_rate", "lost_share"):
        assert round(figures[key], 4) == pytest.approx(expected[key], abs=1e-9), key
    assert result["errors"].shape == (figures["points"], 3)
    assert np.median(result["errors"][:, 1]) == pytest.approx(figures["median_m"])
    # Another seed is another run.
    assert rt.replay(bundle, log, particles=1000, seed=6)["ground_truth"]["mean_m"] != figures["mean_m"]


def test_events_pushed_one_by_one_give_the_replayed_track(office_bundle, office_walk):
    bundle, log = rt.Bundle(str(office_bundle)), rt.read_log(str(office_walk))
    whole = rt.Localizer(bundle, particles=500, seed=2).push_log(log)
    assert whole.shape[1] == len(rt.ESTIMATE_COLUMNS)

    localizer = rt.Localizer(bundle, particles=500, seed=2)
    assert localizer.estimate is None
    rows = []
    for i in range(len(log)):
        if localizer.push(log[i]):
            rows.append(localizer.estimate)
            particles = localizer.particles
    np.testing.assert_array_equal(np.array(rows), whole)
    assert localizer.update_count == len(whole)
    assert particles.shape == (500, len(rt.PARTICLE_COLUMNS))
    weight = rt.PARTICLE_COLUMNS.index("weight")
    assert particles[:, weight].sum() == pytest.approx(1.0)


def test_events_made_in_python_drive_the_filter(office_bundle):
    # Standing still at a known start: accelerometer at rest, the filter updates on its timeout.
    localizer = rt.Localizer(rt.Bundle(str(office_bundle)), particles=200)
    localizer.start_at(28.9, 11.75, 0)
    updates = sum(localizer.push(rt.accelerometer(t, 0.0, 0.0, 9.81)) for t in range(0, 10_000, 20))
    assert updates >= 1
    x, y, floor = (localizer.estimate[rt.ESTIMATE_COLUMNS.index(c)] for c in ("x", "y", "floor"))
    assert np.hypot(x - 28.9, y - 11.75) < 2.0 and floor == 0
    with pytest.raises(ValueError, match="start .* on floor 0"):
        localizer.start_at(-500.0, -500.0, 0)


@pytest.mark.parametrize("name, fmt, events", [
    ("logs/native_damaged.log", "native", 12),
    ("logs/ipin_damaged.txt", "ipin", 13),
    ("ilc/site/F1/path_data_files/walk_damaged.txt", "ilc", None),
])
def test_every_log_format_reads_and_replays(office_bundle, name, fmt, events):
    log = rt.read_log(str(SOURCE_DIR / "tests/data" / name))
    assert log.format == fmt and log.skipped_lines > 0
    if events is not None:
        assert len(log) == events
    assert rt.read_log(str(SOURCE_DIR / "tests/data" / name), format=fmt).format == fmt
    result = rt.replay(rt.Bundle(str(office_bundle)), log, particles=100)
    assert result["estimates"].shape[1] == len(rt.ESTIMATE_COLUMNS)


def test_unreadable_logs_raise_naming_the_file(work):
    with pytest.raises(rt.LogError, match="no-such.log"):
        rt.read_log(str(work / "no-such.log"))
    with pytest.raises(rt.LogError, match="unknown log format 'csv'"):
        rt.read_log(str(work / "no-such.log"), format="csv")
