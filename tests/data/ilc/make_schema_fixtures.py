#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the ILC-layout fixtures in three property schemas that other survey exports use.

Each is a small two-floor mall drawn in metres and written as WGS-84 lon/lat:
- mall-floor-property: the outline is the first MultiPolygon with a "floor" property ("F1") and
  no "type"; shop corners shared by neighbours are drawn 8-9 mm apart, and one shop is a 6 mm
  sliver (dropped on import).
- mall-category: the outline has category "floor" and floor_num, and is not the first feature;
  the folders are named "ground" and "first", so the elevations come from floor_num.
- mall-unlabelled: nothing marks the outline; it is the largest polygon, holding the shops. The
  folders are named B1 and 1F.
Run from this folder: python3 make_schema_fixtures.py
"""
import json
import math
import os

LON0, LAT0 = 113.9400, 22.5400  # somewhere in a city of malls
M_PER_DEG_LAT = 110574.0
M_PER_DEG_LON = 111320.0 * math.cos(math.radians(LAT0))


def lonlat(x, y):
    return [round(LON0 + x / M_PER_DEG_LON, 10), round(LAT0 + y / M_PER_DEG_LAT, 10)]


def ring(points):
    r = [lonlat(x, y) for x, y in points]
    return r + [r[0]]


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def feature(properties, geometry_type, coordinates):
    return {"type": "Feature", "properties": properties,
            "geometry": {"type": geometry_type, "coordinates": coordinates}}


OUTLINE = [(0, 0), (60, 0), (60, 40), (36, 40), (36, 44), (24, 44), (24, 40), (0, 40)]
ATRIUM = rect(25, 18, 35, 24)


def shops(shift):
    """South row of four shops sharing walls, north row of two; shift moves the floor's drawing."""
    sx, sy = shift
    s = lambda pts: [(x + sx, y + sy) for x, y in pts]
    return [
        # corner (15, 2) of the next shop is drawn 9 mm off
        ("s1", s(rect(5, 2, 15, 10))),
        ("s2", s([(15.009, 2), (25, 2), (25, 10), (15, 10.009)])),
        # an extra corner 8 mm from (35, 10)
        ("s3", s([(25, 2), (35, 2), (35, 10), (34.992, 10), (25, 10)])),
        ("s4", s(rect(35, 2, 45, 10))),
        ("n1", s(rect(8, 30, 20, 38))),
        ("n2", s(rect(40, 30, 52, 38))),
    ]


SLIVER = [(47, 20), (50, 20), (50, 20.006), (47, 20.006)]


def write(folder, floor, collection, width=60.0, height=44.0):
    os.makedirs(os.path.join(folder, floor), exist_ok=True)
    with open(os.path.join(folder, floor, "geojson_map.json"), "w", encoding="utf-8") as f:
        json.dump(collection, f, ensure_ascii=False, indent=1)
        f.write("\n")
    with open(os.path.join(folder, floor, "floor_info.json"), "w", encoding="utf-8") as f:
        json.dump({"map_info": {"width": width, "height": height}}, f)
        f.write("\n")


def mall_floor_property():
    for floor, shift in (("F1", (0, 0)), ("F2", (0.5, 0))):
        features = [feature({"floor": floor, "name": "Harbour Mall " + floor}, "MultiPolygon",
                            [[ring(OUTLINE), ring(ATRIUM)]])]
        for shop_id, points in shops(shift):
            features.append(feature({"id": shop_id, "name": "Shop " + shop_id.upper(), "shop_type": "retail"},
                                    "Polygon", [ring(points)]))
        if floor == "F1":
            features.append(feature({"id": "sliver", "name": "", "shop_type": "gap"}, "Polygon", [ring(SLIVER)]))
        write("mall-floor-property", floor, {"type": "FeatureCollection", "features": features})


def mall_category():
    for folder, floor_num in (("ground", 1), ("first", 2)):
        features = []
        for shop_id, points in shops((0, 0))[:3]:
            features.append(feature({"id": shop_id, "category": "shop", "title": "Unit " + shop_id},
                                    "Polygon", [ring(points)]))
        features.insert(2, feature({"category": "floor", "floor_num": floor_num, "title": "Level %d" % floor_num},
                                   "MultiPolygon", [[ring(OUTLINE)]]))
        write("mall-category", folder, {"type": "FeatureCollection", "features": features})


def mall_unlabelled():
    for floor in ("B1", "1F"):
        features = [feature({"label": "Kiosk"}, "Polygon", [ring(rect(28, 26, 31, 28))])]
        features.append(feature({"label": "Concourse"}, "Polygon", [ring(OUTLINE), ring(ATRIUM)]))
        for shop_id, points in shops((0, 0))[3:]:
            features.append(feature({"label": "Store " + shop_id}, "Polygon", [ring(points)]))
        write("mall-unlabelled", floor, {"type": "FeatureCollection", "features": features})


if __name__ == "__main__":
    mall_floor_property()
    mall_category()
    mall_unlabelled()
