# SPDX-License-Identifier: Apache-2.0
"""Bundle: floors, rooms and mesh as the runtime decodes them, and a clear error for a bad file."""

import re

import numpy as np
import pytest

import libfloor_rt as rt
from conftest import FLOOR_LOCALIZE, run


def test_floors_rooms_and_mesh_match_floor_localize_info(office_bundle):
    bundle = rt.Bundle(str(office_bundle))
    info = run(FLOOR_LOCALIZE, "info", "--bundle", office_bundle)
    assert re.search(r"^building: +(\S+) ", info, re.M).group(1) == bundle.building_id
    floors = re.findall(r"^floor (\d+): +(\S+) ", info, re.M)
    assert [(int(i), floor_id) for i, floor_id in floors] == [(f["index"], f["id"]) for f in bundle.floors]
    assert len(bundle.floors) == 2
    assert bundle.floor_index(bundle.floors[1]["id"]) == 1 and bundle.floor_index("no-such-floor") == -1

    vertex_count, triangle_count = map(int, re.search(r"navigation mesh: (\d+) vertices, (\d+) triangles", info).groups())
    vertices, triangles = bundle.mesh_vertices, bundle.mesh_triangles
    assert vertices.dtype == np.float32 and vertices.shape == (vertex_count, 3)
    assert triangles.dtype == np.uint32 and triangles.shape == (triangle_count, 3)
    assert triangles.max() < len(vertices)
    assert set(np.unique(bundle.mesh_triangle_floors)) == {0, 1}
    assert bundle.mesh_triangle_elements.max() < len(bundle.elements)

    room_count, poi_count = map(int, re.search(r"places: +(\d+) rooms, (\d+) points of interest", info).groups())
    assert len(bundle.rooms) == room_count and len(bundle.places) == room_count + poi_count
    kitchen = next(r for r in bundle.rooms if r["name"] == "1.05 Kitchen")
    assert kitchen["floor"] == 1 and kitchen["outline"].shape[1] == 2 and len(kitchen["outline"]) >= 3


def test_a_damaged_bundle_is_refused_naming_the_file(office_bundle, work):
    damaged = work / "damaged.floorbundle"
    data = bytearray(office_bundle.read_bytes())
    data[-1] ^= 0xFF  # the last byte of the last chunk: its checksum no longer matches
    damaged.write_bytes(bytes(data))
    with pytest.raises(rt.BundleError, match=r"damaged\.floorbundle: checksum-mismatch: chunk \d+ \(\w{4}\) checksum"):
        rt.Bundle(str(damaged))
    with pytest.raises(rt.BundleError, match="missing.floorbundle: cannot read the file"):
        rt.Bundle(str(work / "missing.floorbundle"))
