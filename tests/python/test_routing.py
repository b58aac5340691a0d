# SPDX-License-Identifier: Apache-2.0
"""Router: the route floor-localize route finds, by place names and by points, with its failures."""

import json

import numpy as np
import pytest

import libfloor_rt as rt
from conftest import FLOOR_LOCALIZE, run


def test_route_equals_floor_localize_route(office_bundle):
    router = rt.Router(rt.Bundle(str(office_bundle)))
    route = router.route((2.0, 7.5, 0), (22.0, 4.0, 1), profile="step-free")
    native = json.loads(run(FLOOR_LOCALIZE, "route", "--bundle", office_bundle, "--from", "2,7.5,0", "--to", "22,4,1",
                            "--profile", "step-free", "--json"))
    assert route["status"] == native["status"] == "ok"
    assert round(route["length_m"], 3) == pytest.approx(native["length_m"], abs=1e-9)
    assert len(route["points"]) == len(native["points"])
    np.testing.assert_allclose(route["points"][:, :3], [[p["x"], p["y"], p["z"]] for p in native["points"]], atol=5e-4)
    assert route["moves"] == [p["move"] for p in native["points"]]
    assert "elevator" in route["moves"] and "stairs" not in route["moves"]
    assert route["instructions"] == [i["text"] for i in native["instructions"]]


def test_route_by_place_names_and_failures(office_bundle):
    router = rt.Router(rt.Bundle(str(office_bundle)))
    route = router.route("0.02 Office", "1.05 Kitchen")
    assert route["status"] == "ok" and "stairs" in route["moves"]
    assert route["instructions"][-1] == "arrive at 1.05 Kitchen"
    closed = router.route((2.0, 7.5, 0), (22.0, 4.0, 1), profile="step-free", closed=["elevator-1"])
    assert closed["status"] == "no-route" and "elevator 'elevator-1' (closed)" in closed["message"]
    with pytest.raises(ValueError, match="to 'no such room'"):
        router.route("0.02 Office", "no such room")
    with pytest.raises(ValueError, match="profile 'fast'"):
        router.route("0.02 Office", "1.05 Kitchen", profile="fast")
