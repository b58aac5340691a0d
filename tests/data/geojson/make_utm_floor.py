#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes utm32n-office.geojson: an architect's GeoJSON export of a small office floor in UTM
zone 32N metres (EPSG:32632, Hamburg), as such exports come:
- walls as thin polygons (outer walls 30 cm, partitions 20 cm), the partitions broken where a
  door polygon fills the gap; a window and the entrance door drawn over an unbroken wall;
- a stair polygon in the corridor up to a gallery on level 1, a lift on both levels, a desk;
- a feature with null geometry, an annotation point, hand-typed type names ("Wa",
  "Stairscase" mapped in utm32n-mapping.json; "Windw" left unmapped).
Run from this folder: python3 make_utm_floor.py
"""
import json

EAST, NORTH = 566557.0, 5932837.0  # the plan's south-west corner in UTM 32N


def ring(points):
    r = [[round(EAST + x, 3), round(NORTH + y, 3)] for x, y in points]
    return [r + [r[0]]]


def box(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


features = []


def add(kind, level, geometry, name=None):
    properties = {"type": kind, "level": level}
    if name:
        properties["name"] = name
    features.append({"type": "Feature", "properties": properties, "geometry": geometry})


def polygon(points):
    return {"type": "Polygon", "coordinates": ring(points)}


# Ground floor (level 0): office 1 | corridor | office 2, 20 m x 10 m.
for points in (box(-0.15, -0.15, 20.15, 0.15), box(-0.15, 9.85, 20.15, 10.15),
               box(-0.15, 0.15, 0.15, 9.85), box(19.85, 0.15, 20.15, 9.85)):
    add("Wall", 0, polygon(points))
add("Wall", 0, polygon(box(7.9, 0.15, 8.1, 4.0)))
add("Wa", 0, polygon(box(7.9, 5.0, 8.1, 9.85)))  # a typo the mapping knows
add("Wall", 0, polygon(box(11.9, 0.15, 12.1, 6.0)))
add("Wall", 0, polygon(box(11.9, 7.0, 12.1, 9.85)))
add("Door", 0, polygon(box(7.9, 4.0, 8.1, 5.0)), "Office 1")
add("Door", 0, polygon(box(11.9, 6.0, 12.1, 7.0)), "Office 2")
add("Door", 0, polygon(box(9.5, -0.15, 11.0, 0.15)), "Entrance")
add("Window", 0, polygon(box(2.0, -0.15, 4.0, 0.15)))
add("Windw", 0, polygon(box(15.0, -0.15, 17.0, 0.15)))  # a typo nothing maps
add("Room", 0, polygon(box(0.15, 0.15, 7.9, 9.85)), "Office 1")
add("Corridor", 0, polygon(box(8.1, 0.15, 11.9, 9.85)), "Corridor")
add("Room", 0, polygon(box(12.1, 0.15, 19.85, 9.85)), "Office 2")
add("Stairscase", 0, polygon([(9.0, 2.0), (10.2, 2.0), (10.2, 8.0), (9.0, 8.0)]), "Stair to gallery")
add("Lift", 0, polygon(box(18.0, 8.0, 19.4, 9.4)), "Lift")
add("Desk", 0, polygon(box(1.0, 7.0, 3.0, 8.0)), "Desk")
add("Annotation", 0, {"type": "Point", "coordinates": [EAST + 4.0, NORTH + 5.0]}, "Office 1 label")
add("Room", 0, None, "Storage (not drawn)")
# Level 1: a gallery along the north side, reached by the stair and the lift.
add("Floor", 1, polygon(box(8.0, 8.0, 20.0, 10.0)), "Gallery")
add("Lift", 1, polygon(box(18.0, 8.0, 19.4, 9.4)), "Lift")

collection = {
    "type": "FeatureCollection",
    "name": "office_floor_export",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32632"}},
    "features": features,
}
with open("utm32n-office.geojson", "w", encoding="utf-8") as f:
    json.dump(collection, f, indent=1)
    f.write("\n")
