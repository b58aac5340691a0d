#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the DXF fixtures of tests/libfloor/import/test_dxf_import.cpp (run from anywhere; the
files are committed, so the tests need no Python). Two small plans an architect's CAD program
could have saved:

office-r2000.dxf  R2000 (AC1015), millimetres ($INSUNITS 4), handles on every entity:
  a 10 m x 6 m office, outer walls one closed LWPOLYLINE of centre lines, a LINE wall at
  x = 6 m, a 200 mm wall drawn as a closed bar polyline from (6, 3) to (10, 3), two INSERTs of a
  900 mm door block (one rotated 90 degrees), a window as a closed polyline, two rooms and a
  room with a bulged (arc) corner side, furniture: a CIRCLE column and a desk with bulged ends,
  a TEXT label on an annotation layer the mapping leaves out.
plan-r12.dxf  R12 (AC1009), metres ($INSUNITS 6), no handles: an 8 m x 5 m room as a closed
  old-style POLYLINE (VERTEX ... SEQEND), a bay wall as an ARC, a door block INSERT, a
  dimension line on layer DIMS that the mapping does not name.
no-units.dxf  the R12 plan without $INSUNITS: its scale is unknown, so it does not import.
nested-blocks.dxf  R2000, metres, for the editor's DXF background (test_dxf_lines.cpp): block
  LEAF (a 1 m LINE along x), block PAIR inserting LEAF twice (once at (0, 1) turned 90 degrees),
  PAIR inserted at (10, 0) at scale 2 turned 90 degrees, block LOOP holding a LINE and an INSERT
  of itself, and an INSERT of a block the drawing does not define.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Dxf:
    def __init__(self, version, units, handles):
        self.out = []
        self.handles = handles
        self.next_handle = 0x100
        self.version = version
        self.units = units

    def pair(self, code, value):
        self.out.append(f"{code:>3}")
        self.out.append(str(value))

    def entity(self, kind, layer, subclass=None):
        self.pair(0, kind)
        if self.handles:
            self.pair(5, f"{self.next_handle:X}")
            self.next_handle += 1
            self.pair(100, "AcDbEntity")
        self.pair(8, layer)
        if self.handles and subclass:
            self.pair(100, subclass)

    def header(self):
        self.pair(0, "SECTION")
        self.pair(2, "HEADER")
        self.pair(9, "$ACADVER")
        self.pair(1, self.version)
        if self.units is not None:
            self.pair(9, "$INSUNITS")
            self.pair(70, self.units)
        self.pair(0, "ENDSEC")

    def layers(self, names):
        self.pair(0, "SECTION")
        self.pair(2, "TABLES")
        self.pair(0, "TABLE")
        self.pair(2, "LAYER")
        self.pair(70, len(names))
        for name in names:
            self.pair(0, "LAYER")
            self.pair(2, name)
            self.pair(70, 0)
            self.pair(62, 7)
            self.pair(6, "CONTINUOUS")
        self.pair(0, "ENDTAB")
        self.pair(0, "ENDSEC")

    def line(self, layer, a, b):
        self.entity("LINE", layer, "AcDbLine")
        for code, v in zip((10, 20, 30, 11, 21, 31), (a[0], a[1], 0, b[0], b[1], 0)):
            self.pair(code, v)

    def arc(self, layer, c, r, a0, a1):
        self.entity("ARC", layer, "AcDbCircle")
        self.pair(10, c[0]); self.pair(20, c[1]); self.pair(30, 0); self.pair(40, r)
        if self.handles:
            self.pair(100, "AcDbArc")
        self.pair(50, a0); self.pair(51, a1)

    def circle(self, layer, c, r):
        self.entity("CIRCLE", layer, "AcDbCircle")
        self.pair(10, c[0]); self.pair(20, c[1]); self.pair(30, 0); self.pair(40, r)

    def lwpolyline(self, layer, points, closed, bulges=None):
        self.entity("LWPOLYLINE", layer, "AcDbPolyline")
        self.pair(90, len(points))
        self.pair(70, 1 if closed else 0)
        for i, (x, y) in enumerate(points):
            self.pair(10, x); self.pair(20, y)
            if bulges and bulges[i]:
                self.pair(42, bulges[i])

    def polyline(self, layer, points, closed):  # R12: POLYLINE, VERTEX..., SEQEND
        self.entity("POLYLINE", layer, "AcDb2dPolyline")
        self.pair(66, 1)
        self.pair(10, 0); self.pair(20, 0); self.pair(30, 0)
        self.pair(70, 1 if closed else 0)
        for x, y in points:
            self.entity("VERTEX", layer, "AcDbVertex")
            self.pair(10, x); self.pair(20, y); self.pair(30, 0)
        self.entity("SEQEND", layer)

    def insert(self, layer, block, at, rotation=0, scale=1):
        self.entity("INSERT", layer, "AcDbBlockReference")
        self.pair(2, block)
        self.pair(10, at[0]); self.pair(20, at[1]); self.pair(30, 0)
        self.pair(41, scale); self.pair(42, scale); self.pair(43, scale)
        self.pair(50, rotation)

    def text(self, layer, at, height, value):
        self.entity("TEXT", layer, "AcDbText")
        self.pair(10, at[0]); self.pair(20, at[1]); self.pair(30, 0)
        self.pair(40, height); self.pair(1, value)

    def begin_block(self, name):
        self.pair(0, "BLOCK")
        if self.handles:
            self.pair(5, f"{self.next_handle:X}")
            self.next_handle += 1
        self.pair(8, "0")
        self.pair(2, name)
        self.pair(70, 0)
        self.pair(10, 0); self.pair(20, 0); self.pair(30, 0)
        self.pair(3, name)

    def end_block(self):
        self.pair(0, "ENDBLK")
        if self.handles:
            self.pair(5, f"{self.next_handle:X}")
            self.next_handle += 1
        self.pair(8, "0")

    def section(self, name):
        self.pair(0, "SECTION")
        self.pair(2, name)

    def endsec(self):
        self.pair(0, "ENDSEC")

    def write(self, name):
        self.pair(0, "EOF")
        with open(os.path.join(HERE, name), "w", newline="\r\n") as f:
            f.write("\n".join(self.out) + "\n")


def door_block(d, name, width):
    """Door leaf open at 90 degrees and its swing: the opening runs along x from the base point."""
    d.begin_block(name)
    d.line("0", (0, 0), (0, width))
    d.arc("0", (0, 0), width, 0, 90)
    d.end_block()


def office():
    d = Dxf("AC1015", 4, True)
    d.header()
    d.layers(["0", "A-WALL", "A-DOOR", "A-GLAZ", "A-AREA", "A-FURN", "A-ANNO", "DEFPOINTS"])
    d.section("BLOCKS")
    door_block(d, "DOOR900", 900)
    d.endsec()
    d.section("ENTITIES")
    d.lwpolyline("A-WALL", [(0, 0), (10000, 0), (10000, 6000), (0, 6000)], True)
    d.line("A-WALL", (6000, 0), (6000, 6000))
    d.lwpolyline("A-WALL", [(6000, 2900), (10000, 2900), (10000, 3100), (6000, 3100)], True)
    d.insert("A-DOOR", "DOOR900", (2000, 0))
    d.insert("A-DOOR", "DOOR900", (6000, 1000), rotation=90)
    d.lwpolyline("A-GLAZ", [(1000, 5950), (2500, 5950), (2500, 6050), (1000, 6050)], True)
    d.lwpolyline("A-AREA", [(0, 0), (6000, 0), (6000, 6000), (0, 6000)], True)
    d.lwpolyline("A-AREA", [(6000, 0), (10000, 0), (10000, 2900), (6000, 2900)], True)
    # a meeting room whose north side bows 400 mm inwards, away from the wall: from (10, 6) west
    # to (6, 6) a negative bulge (clockwise) bends to the left of the way, south
    d.lwpolyline("A-AREA", [(6000, 3100), (10000, 3100), (10000, 6000), (6000, 6000)], True, [0, 0, -0.2, 0])
    d.circle("A-FURN", (3000, 3000), 150)
    d.lwpolyline("A-FURN", [(800, 1500), (2200, 1500), (2200, 2300), (800, 2300)], True, [0, 1, 0, 1])
    d.text("A-ANNO", (1000, 1000), 250, "OFFICE 1")
    d.endsec()
    d.write("office-r2000.dxf")


def plan_r12(name="plan-r12.dxf", units=6):
    d = Dxf("AC1009", units, False)
    d.header()
    d.layers(["0", "WALLS", "DOORS", "ROOMS", "DIMS"])
    d.section("BLOCKS")
    door_block(d, "D1", 1)
    d.endsec()
    d.section("ENTITIES")
    d.polyline("WALLS", [(0, 0), (8, 0), (8, 5), (0, 5)], True)
    d.arc("WALLS", (8, 2.5), 2.5, 270, 90)
    d.insert("DOORS", "D1", (3, 0))
    d.polyline("ROOMS", [(0, 0), (8, 0), (8, 5), (0, 5)], True)
    d.line("DIMS", (0, -1), (8, -1))
    d.endsec()
    d.write(name)


def nested_blocks():
    d = Dxf("AC1015", 6, True)
    d.header()
    d.layers(["0", "PLAN"])
    d.section("BLOCKS")
    d.begin_block("LEAF")
    d.line("0", (0, 0), (1, 0))
    d.end_block()
    d.begin_block("PAIR")
    d.insert("0", "LEAF", (0, 0))
    d.insert("0", "LEAF", (0, 1), rotation=90)
    d.end_block()
    d.begin_block("LOOP")
    d.line("0", (0, 0), (0, 3))
    d.insert("0", "LOOP", (1, 1))
    d.end_block()
    d.endsec()
    d.section("ENTITIES")
    d.insert("PLAN", "PAIR", (10, 0), rotation=90, scale=2)
    d.insert("PLAN", "LOOP", (0, 0))
    d.insert("PLAN", "MISSING", (5, 5))
    d.endsec()
    d.write("nested-blocks.dxf")


if __name__ == "__main__":
    nested_blocks()
    office()
    plan_r12()
    plan_r12("no-units.dxf", None)
