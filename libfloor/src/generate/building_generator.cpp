// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/generate/seeded_random.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace libfloor {

namespace {

// Dimensions of the office layout, metres.
constexpr double kCorridorWidth = 2.0;
constexpr double kHallWidth = 2.2;
constexpr double kBandTarget = 15.0;      // corridor spacing: two rows of rooms of ~6.5 m
constexpr double kRoomMin = 3.6;
constexpr double kRoomMax = 6.0;
constexpr double kRoomRemainderMin = 3.0;
constexpr double kElevatorSlot = 2.8;
constexpr double kShaftDepth = 2.6;
constexpr double kStairWidth = 1.2;
constexpr double kLandingLength = 1.2;
constexpr double kStairAccess = 1.4;      // free floor in front of both stair ends
constexpr double kTread = 0.28;
constexpr double kMaxRiser = 0.18;
constexpr double kOuterThickness = 0.3;
constexpr double kCoreThickness = 0.25;

struct Row {
    double low = 0.0;
    double high = 0.0;
    bool corridorAtLow = false;  // the corridor wall is the row's lower (y) edge
    double corridorY() const { return corridorAtLow ? low : high; }
};

enum class SlotKind { Office, Meeting, Storage, Copy, Kitchen, Toilet, Server, Stairwell, Elevator };

struct Slot {
    double x0 = 0.0;
    double x1 = 0.0;
    SlotKind kind = SlotKind::Office;
};

// The geometry every floor shares: outline, corridors, hall and core.
struct Layout {
    double width = 0.0;
    double depth = 0.0;
    double floorHeight = 0.0;
    double hallX0 = 0.0;
    double hallX1 = 0.0;
    std::vector<double> corridorCentres;
    std::vector<double> middleWalls;
    std::vector<Row> rows;
    std::size_t coreRow = 1;
    double flight = 0.0;         // horizontal run of one flight
    double stairX0 = 0.0;        // where the flights' lanes begin and end
    double stairX1 = 0.0;
    double laneA = 0.0;          // y of the lane used by stairs leaving even floors
    double laneB = 0.0;
    double stairSlotEnd = 0.0;
    double elevatorSlotEnd = 0.0;
};

int risersPerFlight(double floorHeight) {
    return static_cast<int>(std::ceil(floorHeight / 2.0 / kMaxRiser - 1e-9));
}

double minimumWidth(double floorHeight) {
    const double stairSlot = 2.0 * kStairAccess + 2.0 * kTread * risersPerFlight(floorHeight) + kLandingLength;
    return 2.0 * (stairSlot + kElevatorSlot + kRoomMin) + kHallWidth;
}

void checkOptions(const GeneratorOptions& o) {
    auto fail = [](const std::string& message) { throw std::invalid_argument("generate: " + message); };
    if (o.floors < 1 || o.floors > 200) fail("--floors must be between 1 and 200, got " + std::to_string(o.floors));
    if (!std::isfinite(o.floorHeight) || o.floorHeight < 2.5 || o.floorHeight > 8.0) {
        fail("the floor height must be between 2.5 m and 8 m, got " + std::to_string(o.floorHeight));
    }
    const double minWidth = minimumWidth(o.floorHeight);
    if (!std::isfinite(o.width) || o.width < minWidth || o.width > 5000.0) {
        fail("the width (x) must be between " + std::to_string(minWidth) + " m and 5000 m for a floor height of " +
             std::to_string(o.floorHeight) + " m (room for the hall, the core and rooms), got " +
             std::to_string(o.width));
    }
    if (!std::isfinite(o.depth) || o.depth < 12.0 || o.depth > 5000.0) {
        fail("the depth (y) must be between 12 m and 5000 m, got " + std::to_string(o.depth));
    }
    if (o.accessPoints < 0 || o.accessPoints > 65535) {
        fail("--aps must be between 0 and 65535, got " + std::to_string(o.accessPoints));
    }
}

Layout makeLayout(const GeneratorOptions& o) {
    Layout layout;
    layout.width = o.width;
    layout.depth = o.depth;
    layout.floorHeight = o.floorHeight;
    layout.hallX0 = o.width / 2.0 - kHallWidth / 2.0;
    layout.hallX1 = o.width / 2.0 + kHallWidth / 2.0;
    const int corridors = std::max(1, static_cast<int>(std::lround(o.depth / kBandTarget)));
    const double band = o.depth / corridors;
    for (int k = 0; k < corridors; ++k) {
        const double centre = band * (k + 0.5);
        layout.corridorCentres.push_back(centre);
        if (k > 0) layout.middleWalls.push_back(band * k);
        layout.rows.push_back({band * k, centre - kCorridorWidth / 2.0, false});
        layout.rows.push_back({centre + kCorridorWidth / 2.0, band * (k + 1), true});
    }
    const Row& core = layout.rows[layout.coreRow];
    layout.flight = kTread * risersPerFlight(o.floorHeight);
    layout.stairX0 = layout.hallX1 + kStairAccess;
    layout.stairX1 = layout.stairX0 + 2.0 * layout.flight + kLandingLength;
    layout.stairSlotEnd = layout.stairX1 + kStairAccess;
    layout.elevatorSlotEnd = layout.stairSlotEnd + kElevatorSlot;
    const double middle = (core.low + core.high) / 2.0;
    layout.laneA = middle - (kStairWidth + 0.1) / 2.0;
    layout.laneB = middle + (kStairWidth + 0.1) / 2.0;
    return layout;
}

std::string floorId(int index) { return "F" + std::to_string(index); }

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Vec2 centre(const std::vector<Vec2>& rect) { return (rect[0] + rect[2]) * 0.5; }

// Splits [x0, x1] into rooms of kRoomMin..kRoomMax; the last one takes what is left.
std::vector<Slot> splitIntoRooms(double x0, double x1, SeededRandom& random) {
    std::vector<Slot> slots;
    double x = x0;
    while (x1 - x > 1e-9) {
        double w = random.uniform(kRoomMin, kRoomMax);
        if (x1 - x - w < kRoomRemainderMin) w = x1 - x;
        if (w > 2.0 * kRoomMin + 0.5) w /= 2.0;  // a wide remainder becomes two rooms
        slots.push_back({x, x + w, SlotKind::Office});
        x += w;
    }
    slots.back().x1 = x1;
    return slots;
}

SlotKind randomKind(SeededRandom& random) {
    const double u = random.uniform01();
    if (u < 0.68) return SlotKind::Office;
    if (u < 0.86) return SlotKind::Meeting;
    if (u < 0.94) return SlotKind::Storage;
    return SlotKind::Copy;
}

struct RoomText {
    const char* name;
    const char* category;
};

RoomText roomText(SlotKind kind) {
    switch (kind) {
        case SlotKind::Office: return {"Office", "office"};
        case SlotKind::Meeting: return {"Meeting room", "meeting"};
        case SlotKind::Storage: return {"Storage", "storage"};
        case SlotKind::Copy: return {"Copy room", "copy"};
        case SlotKind::Kitchen: return {"Kitchen", "kitchen"};
        case SlotKind::Toilet: return {"Toilets", "toilet"};
        case SlotKind::Server: return {"Server room", "server"};
        case SlotKind::Stairwell: return {"Stairwell", "stairs"};
        case SlotKind::Elevator: return {"Elevator", "elevator"};
    }
    return {"Room", "room"};
}

// Builds one floor, numbering its elements as it goes.
class FloorWriter {
public:
    FloorWriter(const Layout& layout, int index, SeededRandom& random)
        : m_layout(layout), m_index(index), m_random(random) {
        m_floor.id = floorId(index);
        m_floor.name = index == 0 ? "Ground floor" : "Floor " + std::to_string(index);
        m_floor.elevation = layout.floorHeight * index;
        m_floor.height = layout.floorHeight;
        m_floor.slabThickness = 0.25;
    }

    Floor build() {
        addPolygons();
        addOuterWalls();
        addCorridorsAndHall();
        addRoomRows();
        sortOpenings();
        return std::move(m_floor);
    }

private:
    std::string nextId(const char* kind, int& counter) {
        return m_floor.id + "-" + kind + "-" + std::to_string(++counter);
    }

    std::size_t addWall(Vec2 start, Vec2 end, WallMaterial material, double thickness) {
        Wall wall;
        wall.id = nextId("wall", m_walls);
        wall.start = start;
        wall.end = end;
        wall.material = material;
        wall.thickness = thickness;
        m_floor.walls.push_back(std::move(wall));
        return m_floor.walls.size() - 1;
    }

    void addWindow(std::size_t wall, double offset, double width) {
        Window window;
        window.id = nextId("window", m_windows);
        window.offset = offset;
        window.width = width;
        window.sill = 0.9;
        window.height = std::min(1.5, m_layout.floorHeight - 1.4);
        m_floor.walls[wall].windows.push_back(window);
    }

    void addDoor(std::size_t wall, Door door) {
        door.id = nextId("door", m_doors);
        m_floor.walls[wall].doors.push_back(std::move(door));
    }

    void addRoom(const std::string& name, const char* category, std::vector<Vec2> points, bool walkable,
                 Access access = {}) {
        Room room;
        room.id = nextId("room", m_rooms);
        room.name = name;
        room.category = category;
        room.points = std::move(points);
        room.walkable = walkable;
        room.access = access;
        m_floor.rooms.push_back(std::move(room));
    }

    void addPoi(const std::string& name, const char* category, Vec2 position, Access access = {}) {
        PointOfInterest poi;
        poi.id = nextId("poi", m_pois);
        poi.name = name;
        poi.category = category;
        poi.position = position;
        poi.access = access;
        m_floor.pois.push_back(std::move(poi));
    }

    void addPolygons() {
        FloorPolygon outline;
        outline.id = m_floor.id + "-outline";
        outline.name = "Outline";
        outline.points = rectangle(0.0, 0.0, m_layout.width, m_layout.depth);
        m_floor.polygons.push_back(std::move(outline));
        if (m_index == 0) return;
        // The stair arriving from below runs in lane A from even floors, in lane B from odd ones.
        const double lane = (m_index - 1) % 2 == 0 ? m_layout.laneA : m_layout.laneB;
        const double half = (kStairWidth + 0.1) / 2.0;
        FloorPolygon well;
        well.id = m_floor.id + "-stairwell";
        well.name = "Stairwell opening";
        well.role = PolygonRole::Remove;
        well.points = rectangle(m_layout.stairX0, lane - half, m_layout.stairX1, lane + half);
        m_floor.polygons.push_back(std::move(well));
    }

    void addOuterWalls() {
        const double w = m_layout.width;
        const double d = m_layout.depth;
        m_bottom = addWall({0, 0}, {w, 0}, WallMaterial::Concrete, kOuterThickness);
        m_right = addWall({w, 0}, {w, d}, WallMaterial::Concrete, kOuterThickness);
        m_top = addWall({w, d}, {0, d}, WallMaterial::Concrete, kOuterThickness);
        m_left = addWall({0, d}, {0, 0}, WallMaterial::Concrete, kOuterThickness);
        const double hallMiddle = w / 2.0;
        if (m_index == 0) {
            Door entrance;
            entrance.name = "Main entrance";
            entrance.kind = DoorKind::DoubleSwing;
            entrance.width = 1.8;
            entrance.height = 2.3;
            entrance.offset = hallMiddle - entrance.width / 2.0;
            entrance.opensLeft = true;
            addDoor(m_bottom, entrance);
        } else {
            addWindow(m_bottom, hallMiddle - 0.6, 1.2);
        }
        addWindow(m_top, w - hallMiddle - 0.6, 1.2);
        // Corridor ends get a window in the side walls.
        for (double y : m_layout.corridorCentres) {
            addWindow(m_right, y - 0.5, 1.0);
            addWindow(m_left, d - y - 0.5, 1.0);
        }
    }

    void addCorridorsAndHall() {
        const double w = m_layout.width;
        const double d = m_layout.depth;
        const double hx0 = m_layout.hallX0;
        const double hx1 = m_layout.hallX1;
        // Corridor walls run from the outer wall's centre line (a T-junction) to the hall walls
        // (shared corners); middle walls end on the hall walls' centre lines.
        for (const Row& row : m_layout.rows) {
            const double y = row.corridorY();
            m_corridorWallLeft.push_back(addWall({0, y}, {hx0, y}, WallMaterial::Drywall, 0.12));
            m_corridorWallRight.push_back(addWall({hx1, y}, {w, y}, WallMaterial::Drywall, 0.12));
        }
        for (double y : m_layout.middleWalls) {
            addWall({0, y}, {hx0, y}, WallMaterial::Drywall, 0.15);
            addWall({hx1, y}, {w, y}, WallMaterial::Drywall, 0.15);
        }
        // Hall walls between consecutive corridors: from corridor wall corner to corridor wall corner.
        std::vector<double> breaks{0.0};
        for (double c : m_layout.corridorCentres) {
            breaks.push_back(c - kCorridorWidth / 2.0);
            breaks.push_back(c + kCorridorWidth / 2.0);
        }
        breaks.push_back(d);
        for (std::size_t i = 0; i + 1 < breaks.size(); i += 2) {
            addWall({hx0, breaks[i]}, {hx0, breaks[i + 1]}, WallMaterial::Drywall, 0.15);
            addWall({hx1, breaks[i]}, {hx1, breaks[i + 1]}, WallMaterial::Drywall, 0.15);
        }
        int corridorNumber = 0;
        for (double c : m_layout.corridorCentres) {
            ++corridorNumber;
            const double y0 = c - kCorridorWidth / 2.0;
            const double y1 = c + kCorridorWidth / 2.0;
            addRoom("Corridor " + std::to_string(corridorNumber) + " west", "corridor", rectangle(0, y0, hx0, y1), true);
            addRoom("Corridor " + std::to_string(corridorNumber) + " east", "corridor", rectangle(hx1, y0, w, y1), true);
        }
        addRoom(m_index == 0 ? "Entrance hall" : "Hall", "corridor", rectangle(hx0, 0, hx1, d), true);
        if (m_index == 0) {
            addPoi("Main entrance", "entrance", {w / 2.0, 1.0});
            addPoi("Reception", "reception", {w / 2.0, 3.0});
        }
    }

    // Rooms of one row part, x order; the core and the guaranteed rooms are fixed slots.
    std::vector<Slot> slotsFor(std::size_t rowIndex, bool rightPart) {
        const double x0 = rightPart ? m_layout.hallX1 : 0.0;
        const double x1 = rightPart ? m_layout.width : m_layout.hallX0;
        std::vector<Slot> slots;
        if (rightPart && rowIndex == m_layout.coreRow) {
            slots.push_back({x0, m_layout.stairSlotEnd, SlotKind::Stairwell});
            slots.push_back({m_layout.stairSlotEnd, m_layout.elevatorSlotEnd, SlotKind::Elevator});
            std::vector<Slot> rest = splitIntoRooms(m_layout.elevatorSlotEnd, x1, m_random);
            for (Slot& slot : rest) slot.kind = randomKind(m_random);
            rest.front().kind = SlotKind::Toilet;
            if (rest.size() > 1) rest[1].kind = SlotKind::Toilet;
            slots.insert(slots.end(), rest.begin(), rest.end());
            return slots;
        }
        slots = splitIntoRooms(x0, x1, m_random);
        for (Slot& slot : slots) slot.kind = randomKind(m_random);
        if (!rightPart && rowIndex == m_layout.coreRow) slots.back().kind = SlotKind::Kitchen;
        if (!rightPart && rowIndex == 0 && m_index == 0) slots.front().kind = SlotKind::Server;
        return slots;
    }

    void addRoomRows() {
        for (std::size_t r = 0; r < m_layout.rows.size(); ++r) {
            for (bool rightPart : {false, true}) addRow(r, rightPart);
        }
    }

    void addRow(std::size_t rowIndex, bool rightPart) {
        const Row& row = m_layout.rows[rowIndex];
        const std::vector<Slot> slots = slotsFor(rowIndex, rightPart);
        const double partStart = rightPart ? m_layout.hallX1 : 0.0;
        const std::size_t corridorWall = rightPart ? m_corridorWallRight[rowIndex] : m_corridorWallLeft[rowIndex];
        int toiletCount = 0;
        for (std::size_t i = 0; i < slots.size(); ++i) {
            const Slot& slot = slots[i];
            // The partition on the slot's right edge, between two rooms of this row.
            if (i + 1 < slots.size()) {
                const bool core = slot.kind == SlotKind::Stairwell || slot.kind == SlotKind::Elevator;
                const bool glass = slot.kind == SlotKind::Meeting || slots[i + 1].kind == SlotKind::Meeting;
                const WallMaterial material = core ? WallMaterial::Concrete
                                              : glass ? WallMaterial::Glass : WallMaterial::Drywall;
                addWall({slot.x1, row.low}, {slot.x1, row.high}, material, core ? kCoreThickness : 0.1);
            }
            addWindowsFor(row, rowIndex, slot, i == 0, i + 1 == slots.size(), rightPart);
            addRoomFor(row, slot, toiletCount);
            addDoorFor(row, slot, corridorWall, partStart);
        }
    }

    void addWindowsFor(const Row& row, std::size_t rowIndex, const Slot& slot, bool first, bool last, bool rightPart) {
        if (slot.kind == SlotKind::Stairwell || slot.kind == SlotKind::Elevator) return;
        const double middle = (slot.x0 + slot.x1) / 2.0;
        const double width = std::min(1.8, slot.x1 - slot.x0 - 1.2);
        if (rowIndex == 0) addWindow(m_bottom, middle - width / 2.0, width);
        if (rowIndex + 1 == m_layout.rows.size()) addWindow(m_top, m_layout.width - middle - width / 2.0, width);
        const double rowMiddle = (row.low + row.high) / 2.0;
        const double sideWidth = std::min(1.5, row.high - row.low - 1.2);
        if (first && !rightPart) addWindow(m_left, m_layout.depth - rowMiddle - sideWidth / 2.0, sideWidth);
        if (last && rightPart) addWindow(m_right, rowMiddle - sideWidth / 2.0, sideWidth);
    }

    void addRoomFor(const Row& row, const Slot& slot, int& toiletCount) {
        const RoomText text = roomText(slot.kind);
        char number[16];
        std::snprintf(number, sizeof number, "%d.%02d", m_index, m_rooms + 1);
        const std::string name = std::string(number) + " " + text.name;
        if (slot.kind == SlotKind::Elevator) {
            // The shaft sits on the corridor side; behind it a riser nobody walks into.
            const double back = row.low + kShaftDepth;
            addWall({slot.x0, back}, {slot.x1, back}, WallMaterial::Concrete, 0.2);
            addRoom(std::string(number) + " Riser", "technical", rectangle(slot.x0, back, slot.x1, row.high), false,
                    Access{.wheelchair = true, .restricted = true});
            addPoi("Elevator", "elevator", {(slot.x0 + slot.x1) / 2.0, row.low - kCorridorWidth / 2.0});
            return;
        }
        std::vector<Vec2> points = rectangle(slot.x0, row.low, slot.x1, row.high);
        const Vec2 middle = centre(points);
        Access access;
        if (slot.kind == SlotKind::Server) access.restricted = true;
        std::string roomName = name;
        if (slot.kind == SlotKind::Toilet) roomName += toiletCount++ == 0 ? " (women)" : " (men)";
        addRoom(roomName, text.category, std::move(points), true, access);
        if (slot.kind == SlotKind::Toilet) addPoi(roomName, "toilet", middle);
        if (slot.kind == SlotKind::Kitchen) addPoi("Coffee machine", "kitchen", middle);
        if (slot.kind == SlotKind::Stairwell) addPoi("Stairs", "stairs", {m_layout.hallX1 + 0.85, row.low - 0.5});
    }

    void addDoorFor(const Row& row, const Slot& slot, std::size_t corridorWall, double partStart) {
        Door door;
        const double slotWidth = slot.x1 - slot.x0;
        switch (slot.kind) {
            case SlotKind::Elevator:
                door.kind = DoorKind::Sliding;
                door.width = 1.1;
                door.name = "Elevator door";
                break;
            case SlotKind::Meeting:
                door.kind = slotWidth >= 5.0 ? DoorKind::DoubleSwing : DoorKind::Sliding;
                door.width = slotWidth >= 5.0 ? 1.6 : 1.0;
                break;
            case SlotKind::Stairwell:
                door.width = 1.0;
                door.name = "Stairwell door";
                break;
            case SlotKind::Storage:
                door.kind = m_random.chance(0.5) ? DoorKind::Sliding : DoorKind::Swing;
                break;
            default:
                door.width = m_random.chance(0.3) ? 1.0 : 0.9;
                break;
        }
        if (slot.kind == SlotKind::Server) door.access.restricted = true;
        // Doors keep 0.35 m from the partitions so the opening is inside the wall's own span.
        const double margin = 0.35;
        double start = slot.x0 + margin;
        if (slot.kind == SlotKind::Elevator) {
            start = (slot.x0 + slot.x1 - door.width) / 2.0;
        } else if (slot.kind != SlotKind::Stairwell) {
            start += m_random.uniform(0.0, std::max(0.0, slotWidth - door.width - 2.0 * margin));
        }
        door.offset = start - partStart;
        if (door.kind == DoorKind::Swing) door.hingeAtEnd = m_random.chance(0.5);
        door.opensLeft = row.corridorAtLow;  // into the room: the wall runs along +x
        addDoor(corridorWall, door);
    }

    void sortOpenings() {
        for (Wall& wall : m_floor.walls) {
            std::stable_sort(wall.windows.begin(), wall.windows.end(),
                             [](const Window& a, const Window& b) { return a.offset < b.offset; });
            std::stable_sort(wall.doors.begin(), wall.doors.end(),
                             [](const Door& a, const Door& b) { return a.offset < b.offset; });
        }
    }

    const Layout& m_layout;
    int m_index = 0;
    SeededRandom& m_random;
    Floor m_floor;
    int m_walls = 0;
    int m_doors = 0;
    int m_windows = 0;
    int m_rooms = 0;
    int m_pois = 0;
    std::size_t m_bottom = 0;
    std::size_t m_right = 0;
    std::size_t m_top = 0;
    std::size_t m_left = 0;
    std::vector<std::size_t> m_corridorWallLeft;
    std::vector<std::size_t> m_corridorWallRight;
};

Stair makeStair(const Layout& layout, int lowerIndex) {
    Stair stair;
    stair.id = "stair-" + std::to_string(lowerIndex + 1);
    stair.name = "Stairs " + floorId(lowerIndex) + "-" + floorId(lowerIndex + 1);
    stair.lowerFloor = floorId(lowerIndex);
    stair.upperFloor = floorId(lowerIndex + 1);
    stair.treadDepth = kTread;
    const double h = layout.floorHeight;
    const bool even = lowerIndex % 2 == 0;
    const double lane = even ? layout.laneA : layout.laneB;
    const double direction = even ? 1.0 : -1.0;
    const double x0 = even ? layout.stairX0 : layout.stairX1;
    const double x1 = x0 + direction * layout.flight;
    const double x2 = x1 + direction * kLandingLength;
    const double x3 = x2 + direction * layout.flight;
    stair.quads = {
        {{x0, lane, 0.0}, {x1, lane, h / 2.0}, kStairWidth},
        {{x1, lane, h / 2.0}, {x2, lane, h / 2.0}, kStairWidth},  // the landing
        {{x2, lane, h / 2.0}, {x3, lane, h}, kStairWidth},
    };
    return stair;
}

std::string hexByte(std::uint64_t value) {
    char text[3];
    std::snprintf(text, sizeof text, "%02x", static_cast<unsigned>(value & 0xffu));
    return text;
}

void addAccessPoints(Building& building, const Layout& layout, const GeneratorOptions& o, SeededRandom& random) {
    // A locally administered prefix, so the synthetic BSSIDs never look like a real vendor's.
    const std::uint64_t prefix = random.raw();
    const std::string oui = hexByte((prefix & 0xfcu) | 0x02u) + ":" + hexByte(prefix >> 8) + ":" + hexByte(prefix >> 16);
    for (int f = 0; f < o.floors; ++f) {
        const int onFloor = o.accessPoints / o.floors + (f < o.accessPoints % o.floors ? 1 : 0);
        if (onFloor == 0) continue;
        // Stratified: one AP per cell of a grid shaped like the floor, jittered inside its cell.
        const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(onFloor * layout.width / layout.depth))));
        const int rows = (onFloor + cols - 1) / cols;
        const double cellW = layout.width / cols;
        const double cellD = layout.depth / rows;
        for (int m = 0; m < onFloor; ++m) {
            const int number = static_cast<int>(building.accessPoints.size()) + 1;
            AccessPoint ap;
            ap.id = "ap-" + std::to_string(number);
            ap.name = "AP " + floorId(f) + "." + std::to_string(m + 1);
            const std::string stem = oui + ":" + hexByte(static_cast<std::uint64_t>(number) >> 8) + ":" +
                                     hexByte(static_cast<std::uint64_t>(number));
            const std::uint64_t radio = random.raw() & 0xf0u;
            ap.bssids.push_back(stem + ":" + hexByte(radio));
            if (random.chance(0.4)) ap.bssids.push_back(stem + ":" + hexByte(radio | 1u));  // its 5 GHz BSSID
            const Vec3 position{(m % cols + random.uniform(0.1, 0.9)) * cellW,
                                (m / cols + random.uniform(0.1, 0.9)) * cellD, layout.floorHeight - 0.4};
            if (o.knownApPositions) {
                ap.floor = floorId(f);
                ap.position = position;
            }
            building.accessPoints.push_back(std::move(ap));
        }
    }
}

std::string formatMetres(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

std::size_t leastDoorsPerFloor(const GeneratorOptions& options) {
    try {
        checkOptions(options);
    } catch (const std::invalid_argument&) {
        return 0;
    }
    // splitIntoRooms: a room is at most kRoomMax wide, or kRoomMax plus a remainder under
    // kRoomRemainderMin, which is halved when wider than 2 kRoomMin + 0.5 (7.7 m).
    constexpr double kWidestRoom = 2.0 * kRoomMin + 0.5;
    const Layout layout = makeLayout(options);
    std::size_t doors = 0;
    for (std::size_t r = 0; r < layout.rows.size(); ++r)
        for (const double length : {layout.hallX0, layout.width - layout.hallX1})
            doors += static_cast<std::size_t>(std::ceil(length / kWidestRoom - 1e-9));
    return doors;
}

Building generateBuilding(const GeneratorOptions& options) {
    checkOptions(options);
    const Layout layout = makeLayout(options);
    SeededRandom random(options.seed);

    Building building;
    building.id = "generated-" + std::to_string(options.seed);
    building.name = "Generated office " + formatMetres(options.width) + " x " + formatMetres(options.depth) + " m, " +
                    std::to_string(options.floors) + " floors (seed " + std::to_string(options.seed) + ")";
    building.georeference.origin = GeoOrigin{47.3769, 8.5417, 408.0, {0.0, 0.0, 0.0}, 0.0};
    building.northAngleDeg = 90.0;  // the plan's y axis points north
    building.groundAltitude = 408.0;

    for (int f = 0; f < options.floors; ++f) {
        building.floors.push_back(FloorWriter(layout, f, random).build());
    }
    for (int f = 0; f + 1 < options.floors; ++f) building.stairs.push_back(makeStair(layout, f));
    if (options.floors >= 2) {
        const Row& core = layout.rows[layout.coreRow];
        Elevator elevator;
        elevator.id = "elevator-1";
        elevator.name = "Elevator";
        elevator.shaft = rectangle(layout.stairSlotEnd + kCoreThickness / 2.0, core.low + 0.06,
                                   layout.elevatorSlotEnd - kCoreThickness / 2.0, core.low + kShaftDepth - 0.1);
        for (const Floor& floor : building.floors) elevator.floors.push_back(floor.id);
        building.elevators.push_back(std::move(elevator));
    }
    addAccessPoints(building, layout, options, random);
    return building;
}

}  // namespace libfloor
