// SPDX-License-Identifier: GPL-3.0-or-later
// buildNavMesh: one constrained Delaunay triangulation per floor (CGAL), refined by
// Delaunay_mesher_2, joined across floors along the stairs' upper ends.
#include <libfloor/nav/nav_mesh.hpp>

#include "nav/nav_mesh_constraints.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>

namespace libfloor {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
struct FaceInfo {
    int region = -1;  // index into the floor's region list; -1 outside the walkable surface
};
using VertexBase = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using FaceBaseInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel, CGAL::Constrained_Delaunay_triangulation_face_base_2<Kernel>>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel, FaceBaseInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;

constexpr int kMaxJoinRounds = 12;
constexpr double kOnSegment = 1e-7;       // m: a vertex this close to a joint edge lies on it
constexpr double kWeldHeight = 1e-3;      // m: vertices at one 2D point and this close in z are one
constexpr double kSmallInputAngle = 60.0; // degrees: refinement cannot lift angles next to smaller corners
constexpr double kNearlyDegenerate = 1e-7; // m: a triangle this thin means constraints nearly touch

bool insideRing(const std::vector<Vec2>& ring, Vec2 p) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

bool insideRegion(const SurfaceRegion& region, Vec2 p) {
    if (region.area.outer.size() < 3 || !insideRing(region.area.outer, p)) return false;
    for (const auto& hole : region.area.holes)
        if (hole.size() >= 3 && insideRing(hole, p)) return false;
    return true;
}

struct FloorTriangulation {
    std::unique_ptr<Cdt> cdt = std::make_unique<Cdt>();
    std::vector<const SurfaceRegion*> regions;
    bool dirty = true;
};

Vec2 toVec(const Point& p) { return {p.x(), p.y()}; }

// Which region each face lies in: faces connected without crossing a constraint share one.
void classifyFaces(FloorTriangulation& floor) {
    Cdt& cdt = *floor.cdt;
    std::map<Cdt::Face_handle, bool> seen;  // lookups only
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) {
        f->info().region = -1;
        f->set_in_domain(false);
    }
    for (auto start = cdt.finite_faces_begin(); start != cdt.finite_faces_end(); ++start) {
        Cdt::Face_handle s = start;
        if (seen.count(s)) continue;
        std::vector<Cdt::Face_handle> component{s};
        seen[s] = true;
        bool touchesInfinite = false;
        for (std::size_t head = 0; head < component.size(); ++head) {
            Cdt::Face_handle f = component[head];
            for (int i = 0; i < 3; ++i) {
                if (f->is_constrained(i)) continue;
                Cdt::Face_handle n = f->neighbor(i);
                if (cdt.is_infinite(n)) {
                    touchesInfinite = true;
                    continue;
                }
                if (seen.emplace(n, true).second) component.push_back(n);
            }
        }
        if (touchesInfinite) continue;
        // The largest face's centroid decides.
        Cdt::Face_handle largest = component.front();
        double largestArea = -1.0;
        for (Cdt::Face_handle f : component) {
            const double a = std::abs(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
            if (a > largestArea) {
                largestArea = a;
                largest = f;
            }
        }
        const Point c = CGAL::centroid(largest->vertex(0)->point(), largest->vertex(1)->point(), largest->vertex(2)->point());
        int region = -1;
        for (std::size_t r = 0; r < floor.regions.size(); ++r)
            if (insideRegion(*floor.regions[r], toVec(c))) {
                region = static_cast<int>(r);
                break;
            }
        if (region < 0) continue;
        for (Cdt::Face_handle f : component) {
            f->info().region = region;
            f->set_in_domain(true);
        }
    }
}

void refine(FloorTriangulation& floor, const NavMeshOptions& options) {
    classifyFaces(floor);
    Mesher mesher(*floor.cdt, Criteria(options.shapeBound, options.maxEdgeLength));
    mesher.init(true);  // keep our domain marks
    mesher.refine_mesh();
    classifyFaces(floor);
    floor.dirty = false;
}

struct JointEnd {
    std::vector<double> parameters;                                  // vertices on the joint, along it
    std::vector<std::pair<Cdt::Vertex_handle, Cdt::Vertex_handle>> edges;  // constrained sub-edges along it
    std::vector<std::pair<double, double>> edgeParameters;
};

double parameterOn(const SurfaceJoint& joint, Vec2 p) {
    const Vec2 d = joint.b - joint.a;
    return dot(p - joint.a, d) / dot(d, d);
}

bool onJoint(const SurfaceJoint& joint, Vec2 p) {
    const Vec2 d = joint.b - joint.a;
    const double len = length(d);
    if (len <= 0.0) return false;
    const double t = parameterOn(joint, p);
    return t >= -1e-9 && t <= 1.0 + 1e-9 && std::abs(cross(d, p - joint.a)) / len < kOnSegment;
}

// The constrained edges along the joint that bound faces accepted by `wanted`.
template <typename Wanted>
JointEnd jointEnd(const FloorTriangulation& floor, const SurfaceJoint& joint, Wanted wanted) {
    JointEnd end;
    const Cdt& cdt = *floor.cdt;
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
        if (!cdt.is_constrained(*e)) continue;
        const Cdt::Face_handle f = e->first;
        const int i = e->second;
        const Cdt::Vertex_handle a = f->vertex(Cdt::cw(i));
        const Cdt::Vertex_handle b = f->vertex(Cdt::ccw(i));
        const Vec2 pa = toVec(a->point()), pb = toVec(b->point());
        if (!onJoint(joint, pa) || !onJoint(joint, pb)) continue;
        const Cdt::Face_handle g = f->neighbor(i);
        const bool inF = !cdt.is_infinite(f) && f->info().region >= 0 && wanted(*floor.regions[static_cast<std::size_t>(f->info().region)]);
        const bool inG = !cdt.is_infinite(g) && g->info().region >= 0 && wanted(*floor.regions[static_cast<std::size_t>(g->info().region)]);
        if (!inF && !inG) continue;
        double ta = parameterOn(joint, pa), tb = parameterOn(joint, pb);
        end.edges.emplace_back(a, b);
        end.edgeParameters.emplace_back(std::min(ta, tb), std::max(ta, tb));
        end.parameters.push_back(ta);
        end.parameters.push_back(tb);
    }
    std::sort(end.parameters.begin(), end.parameters.end());
    return end;
}

// Splits the constrained edge (a, b) at p, which lies on it up to rounding.
void splitConstraint(Cdt& cdt, Cdt::Vertex_handle a, Cdt::Vertex_handle b, const Point& p) {
    Cdt::Face_handle f;
    int i = 0;
    if (!cdt.is_edge(a, b, f, i)) return;
    cdt.remove_constrained_edge(f, i);
    const Cdt::Vertex_handle v = cdt.insert(p, f);
    if (v == a || v == b) {
        cdt.insert_constraint(a, b);
        return;
    }
    cdt.insert_constraint(a, v);
    cdt.insert_constraint(v, b);
}

// Puts the vertices of `from` that lie inside a sub-edge of `to` into `to`. Returns whether any.
bool transfer(const FloorTriangulation& fromFloor, const JointEnd& from, FloorTriangulation& toFloor, const JointEnd& to,
              const SurfaceJoint& joint) {
    bool changed = false;
    std::vector<Point> points;
    for (const auto& [a, b] : from.edges) {
        points.push_back(a->point());
        points.push_back(b->point());
    }
    (void)fromFloor;
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    for (const Point& p : points) {
        const double t = parameterOn(joint, toVec(p));
        for (std::size_t k = 0; k < to.edges.size(); ++k) {
            const auto [t0, t1] = to.edgeParameters[k];
            const double slack = 1e-9;
            if (t > t0 + slack && t < t1 - slack) {
                splitConstraint(*toFloor.cdt, to.edges[k].first, to.edges[k].second, p);
                classifyFaces(toFloor);
                toFloor.dirty = true;
                return true;  // the sub-edge list is stale now; the caller scans again
            }
        }
    }
    return changed;
}

// Whether inserting the constraints had to construct vertices (two of them crossed: the
// crossing was rounded, inexactly) or left a triangle thinner than kNearlyDegenerate.
bool nearlyDegenerate(const Cdt& cdt, std::size_t inputPoints) {
    if (cdt.number_of_vertices() > inputPoints) return true;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        const Vec2 a = toVec(f->vertex(0)->point()), b = toVec(f->vertex(1)->point()), c = toVec(f->vertex(2)->point());
        const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
        if (!(std::abs(cross(b - a, c - a)) / longest >= kNearlyDegenerate)) return true;
    }
    return false;
}

double angleAt(Vec2 a, Vec2 b, Vec2 c) {  // at a
    const Vec2 u = b - a, v = c - a;
    return std::atan2(std::abs(cross(u, v)), dot(u, v)) * 180.0 / std::numbers::pi;
}

// Whether a face touches a vertex where two constrained edges meet at less than 60°.
bool touchesSmallInputAngle(const Cdt& cdt, Cdt::Face_handle face) {
    for (int k = 0; k < 3; ++k) {
        const Cdt::Vertex_handle v = face->vertex(k);
        std::vector<Vec2> directions;
        auto e = cdt.incident_edges(v), done = e;
        if (e == nullptr) continue;
        do {
            if (!cdt.is_infinite(*e) && cdt.is_constrained(*e)) {
                const Cdt::Vertex_handle a = e->first->vertex(Cdt::cw(e->second));
                const Cdt::Vertex_handle b = e->first->vertex(Cdt::ccw(e->second));
                const Cdt::Vertex_handle other = a == v ? b : a;
                directions.push_back(toVec(other->point()) - toVec(v->point()));
            }
        } while (++e != done);
        for (std::size_t i = 0; i < directions.size(); ++i)
            for (std::size_t j = i + 1; j < directions.size(); ++j)
                if (angleAt({0, 0}, directions[i], directions[j]) < kSmallInputAngle) return true;
    }
    return false;
}

}  // namespace

rt::NavMeshView NavMesh::view() const {
    return {static_cast<std::uint16_t>(floorIds.size()), vertices, triangles, elevatorStops, cabinTriangles};
}

double smallestAngleDegrees(const NavMesh& mesh, std::uint32_t triangle) {
    const rt::NavTriangle& t = mesh.triangles[triangle];
    Vec2 p[3];
    for (int i = 0; i < 3; ++i) p[i] = {mesh.vertices[t.v[i]].x, mesh.vertices[t.v[i]].y};
    return std::min({angleAt(p[0], p[1], p[2]), angleAt(p[1], p[2], p[0]), angleAt(p[2], p[0], p[1])});
}

NavMesh buildNavMesh(const Building& building, const WalkableSurface& surface, const NavMeshOptions& rawOptions,
                     const WorkProgress& progress) {
    NavMesh mesh;
    NavMeshOptions options = rawOptions;
    if (!std::isfinite(options.maxEdgeLength) || options.maxEdgeLength <= 0.0) options.maxEdgeLength = 2.0;
    // CGAL guarantees termination only up to about 20.7°.
    if (!std::isfinite(options.shapeBound) || options.shapeBound <= 0.0 || options.shapeBound > 0.125) options.shapeBound = 0.125;

    for (const Floor& floor : building.floors) mesh.floorIds.push_back(floor.id);
    // Regions name their floor by id: two floors of one id would put both floors' regions into
    // one triangulation, overlapping, which CGAL's mesher does not survive.
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (building.floors[i].id == building.floors[j].id) {
                mesh.diagnostics.push_back({Severity::Error, "navmesh-duplicate-floor", building.floors[i].id,
                                            "/floors/" + std::to_string(i), 0, 0,
                                            "floors " + std::to_string(j) + " and " + std::to_string(i) + " are both called '" +
                                                building.floors[i].id + "'; no navigation mesh is built",
                                            "Give every floor its own id (validate reports it as duplicate-id)."});
                mesh.floorIds.clear();
                return mesh;
            }
    auto floorIndex = [&](const std::string& id) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < mesh.floorIds.size(); ++i)
            if (mesh.floorIds[i] == id) return i;
        return std::nullopt;
    };

    std::vector<FloorTriangulation> floors(building.floors.size());
    for (const SurfaceRegion& region : surface.regions) {
        const auto f = floorIndex(region.floorId);
        if (!f) {
            mesh.diagnostics.push_back({Severity::Error, "navmesh-unknown-floor", region.elementId, "", 0, 0,
                                        "a walkable region of '" + region.elementId + "' names floor '" + region.floorId +
                                            "', which does not exist; it is left out of the mesh", ""});
            continue;
        }
        floors[*f].regions.push_back(&region);
    }
    // Shares of the work: constraints, refinement (the bulk), triangles out.
    const WorkProgress insertProgress = progress.part(0.0, 0.2);
    const WorkProgress refineProgress = progress.part(0.2, 0.7);
    const WorkProgress outputProgress = progress.part(0.7, 1.0);
    const auto share = [&](std::size_t done) { return static_cast<double>(done) / static_cast<double>(floors.size()); };
    for (std::size_t fi = 0; fi < floors.size(); ++fi) {
        FloorTriangulation& floor = floors[fi];
        insertProgress.checkpoint(share(fi));
        std::vector<std::vector<Vec2>> rings;
        for (const SurfaceRegion* region : floor.regions) {
            if (region->area.outer.size() >= 3) rings.push_back(region->area.outer);
            for (const auto& hole : region->area.holes)
                if (hole.size() >= 3) rings.push_back(hole);
        }
        std::set<std::pair<double, double>> inputPoints;
        for (const std::vector<Vec2>& ring : rings) {
            std::vector<Point> points;
            for (Vec2 p : ring) {
                points.emplace_back(p.x, p.y);
                inputPoints.emplace(p.x, p.y);
            }
            floor.cdt->insert_constraint(points.begin(), points.end(), true);
        }
        // Constraints that cross, or nearly touch, break the refinement: such a floor is
        // triangulated again from its constraints snap-rounded. Clean floors keep their exact
        // input, so their meshes stay as they were.
        if (nearlyDegenerate(*floor.cdt, inputPoints.size())) {
            floor.cdt = std::make_unique<Cdt>();
            for (const std::vector<Vec2>& polyline : detail::snapRoundedConstraints(rings)) {
                std::vector<Point> points;
                for (Vec2 p : polyline) points.emplace_back(p.x, p.y);
                floor.cdt->insert_constraint(points.begin(), points.end(), false);
            }
        }
    }

    // Joints where a stair meets a floor other than its own: both triangulations must end up
    // with the same vertices along the joint.
    struct CrossJoint {
        const SurfaceJoint* joint;
        std::size_t stairFloor;
        std::size_t otherFloor;
    };
    std::vector<CrossJoint> crossJoints;
    // Every edge of a stair's outline that lies at the other floor's height is joined: the end
    // edge of a sloped quad, and all edges of a landing level with that floor.
    std::vector<std::unique_ptr<SurfaceJoint>> jointEdges;
    for (const SurfaceJoint& joint : surface.joints) {
        const auto other = floorIndex(joint.floorId);
        if (!other || !joint.connected) continue;
        for (const SurfaceRegion& region : surface.regions) {
            if (region.elementId != joint.elementId || !(region.slope || region.surfaceClass == SurfaceClass::Landing ||
                                                         region.surfaceClass == SurfaceClass::Escalator))
                continue;
            const auto own = floorIndex(region.floorId);
            if (!own || *own == *other) continue;
            const auto& ring = region.area.outer;
            for (std::size_t i = 0; i < ring.size(); ++i) {
                const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
                if (std::abs(surfaceHeightAt(region, a) - joint.z) > kWeldHeight ||
                    std::abs(surfaceHeightAt(region, b) - joint.z) > kWeldHeight || distance(a, b) < 1e-9)
                    continue;
                jointEdges.push_back(std::make_unique<SurfaceJoint>(SurfaceJoint{joint.elementId, joint.floorId, a, b, joint.z, true}));
                crossJoints.push_back({jointEdges.back().get(), *own, *other});
            }
        }
    }
    bool joined = false;
    for (int round = 0; round < kMaxJoinRounds && !joined; ++round) {
        for (std::size_t fi = 0; fi < floors.size(); ++fi) {
            // Later rounds refine only around the joints: report the first round's floors.
            if (round == 0) refineProgress.checkpoint(share(fi));
            else progress.throwIfStopped();
            if (floors[fi].dirty) refine(floors[fi], options);
        }
        joined = true;
        for (const CrossJoint& cross : crossJoints) {
            const std::string& stairId = cross.joint->elementId;
            auto isStair = [&](const SurfaceRegion& r) { return r.elementId == stairId; };
            auto isFlat = [&](const SurfaceRegion& r) { return !r.slope && r.floorId == cross.joint->floorId; };
            // Scan again after every split: the sub-edge lists go stale.
            for (int guard = 0; guard < 10000; ++guard) {
                const JointEnd stairEnd = jointEnd(floors[cross.stairFloor], *cross.joint, isStair);
                const JointEnd floorEnd = jointEnd(floors[cross.otherFloor], *cross.joint, isFlat);
                if (transfer(floors[cross.otherFloor], floorEnd, floors[cross.stairFloor], stairEnd, *cross.joint) ||
                    transfer(floors[cross.stairFloor], stairEnd, floors[cross.otherFloor], floorEnd, *cross.joint)) {
                    joined = false;
                    continue;
                }
                break;
            }
        }
    }
    for (FloorTriangulation& floor : floors)
        if (floor.dirty) {
            classifyFaces(floor);
            floor.dirty = false;
        }
    if (!joined)
        mesh.diagnostics.push_back({Severity::Warning, "navmesh-joint-unmatched", "", "", 0, 0,
                                    "refinement kept splitting a stair's upper end differently from its floor; some stairs may not join edge to edge",
                                    "shorten maxEdgeLength"});

    // Element ids and access flags.
    std::map<std::string, std::uint32_t> elementIndex;
    auto elementOf = [&](const std::string& id) {
        auto [it, added] = elementIndex.emplace(id, static_cast<std::uint32_t>(mesh.elementIds.size()));
        if (added) mesh.elementIds.push_back(id);
        return it->second;
    };
    auto flagsOf = [&](const SurfaceRegion& region) {
        std::uint8_t flags = 0;
        auto apply = [&](const Access& access) {
            if (access.restricted) flags |= rt::kNavRestricted;
            if (!access.wheelchair) flags |= rt::kNavNoWheelchair;
        };
        if (region.surfaceClass == SurfaceClass::Door) {
            for (const Floor& f : building.floors)
                for (const Wall& w : f.walls)
                    for (const Door& d : w.doors)
                        if (d.id == region.elementId) apply(d.access);
        } else if (region.surfaceClass == SurfaceClass::Elevator) {
            for (const Elevator& e : building.elevators)
                if (e.id == region.elementId) apply(e.access);
        } else if (region.surfaceClass != SurfaceClass::Floor && region.surfaceClass != SurfaceClass::Outdoor) {
            for (const Stair& s : building.stairs)
                if (s.id == region.elementId) apply(s.access);
        }
        return flags;
    };

    // Vertices, welded by exact 2D position and height.
    std::map<std::pair<double, double>, std::vector<std::pair<double, std::uint32_t>>> weld;
    auto vertexAt = [&](const Point& p, double z) {
        auto& slot = weld[{p.x(), p.y()}];
        for (const auto& [zz, index] : slot)
            if (std::abs(zz - z) < kWeldHeight) return index;
        const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(z)});
        slot.emplace_back(z, index);
        return index;
    };

    for (std::size_t fi = 0; fi < floors.size(); ++fi) {
        outputProgress.checkpoint(share(fi));
        FloorTriangulation& floor = floors[fi];
        const Cdt& cdt = *floor.cdt;
        // Triangles grouped by region, in face order inside each.
        std::vector<std::vector<Cdt::Face_handle>> byRegion(floor.regions.size());
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
            if (f->info().region >= 0) byRegion[static_cast<std::size_t>(f->info().region)].push_back(f);
        for (std::size_t r = 0; r < floor.regions.size(); ++r) {
            const SurfaceRegion& region = *floor.regions[r];
            const std::uint32_t element = elementOf(region.elementId);
            const std::uint8_t flags = flagsOf(region);
            for (Cdt::Face_handle f : byRegion[r]) {
                rt::NavTriangle t;
                Vec3 corner[3];
                for (int k = 0; k < 3; ++k) {
                    const Point& p = f->vertex(k)->point();
                    const double z = surfaceHeightAt(region, toVec(p));
                    t.v[k] = vertexAt(p, z);
                    corner[k] = {p.x(), p.y(), z};
                }
                t.floor = static_cast<std::uint16_t>(fi);
                t.surfaceClass = static_cast<std::uint8_t>(region.surfaceClass);
                t.flags = flags;
                t.element = element;
                t.area = static_cast<float>(length(cross(corner[1] - corner[0], corner[2] - corner[0])) / 2.0);
                const auto index = static_cast<std::uint32_t>(mesh.triangles.size());
                mesh.triangles.push_back(t);
                if (smallestAngleDegrees(mesh, index) < std::asin(std::sqrt(options.shapeBound)) * 180.0 / std::numbers::pi - 1e-6 &&
                    touchesSmallInputAngle(cdt, f))
                    mesh.smallAngleTriangles.push_back(index);
            }
        }
    }

    // Shared-edge adjacency in 3D.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::uint32_t, int>>> edges;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = mesh.triangles[t].v[i], b = mesh.triangles[t].v[(i + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].emplace_back(t, i);
        }
    for (const auto& [key, users] : edges) {
        if (users.size() == 2) {
            mesh.triangles[users[0].first].neighbour[users[0].second] = static_cast<std::int32_t>(users[1].first);
            mesh.triangles[users[1].first].neighbour[users[1].second] = static_cast<std::int32_t>(users[0].first);
        } else if (users.size() > 2) {
            mesh.diagnostics.push_back({Severity::Warning, "navmesh-non-manifold", mesh.elementIds[mesh.triangles[users[0].first].element], "", 0, 0,
                                        "an edge of the mesh is shared by " + std::to_string(users.size()) +
                                            " triangles (overlapping surfaces at one height); it is treated as a boundary",
                                        "make sure stairs and floors do not overlap at the same height"});
        }
    }

    // Elevators: one stop per floor served, lowest first.
    for (const Elevator& elevator : building.elevators) {
        std::vector<std::pair<double, std::size_t>> stops;
        for (const std::string& id : elevator.floors)
            if (const auto f = floorIndex(id)) stops.emplace_back(building.floors[*f].elevation, *f);
        std::sort(stops.begin(), stops.end());
        stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
        const auto found = elementIndex.find(elevator.id);
        if (found == elementIndex.end()) {
            if (!stops.empty())
                mesh.diagnostics.push_back({Severity::Warning, "navmesh-elevator-empty", elevator.id, "", 0, 0,
                                            "elevator '" + elevator.id + "' has no cabin area in the walkable surface; it links nothing", ""});
            continue;
        }
        std::uint16_t order = 0;
        for (const auto& [elevation, f] : stops) {
            rt::NavElevatorStop stop;
            stop.element = found->second;
            stop.floor = static_cast<std::uint16_t>(f);
            stop.order = order++;
            stop.firstCabin = static_cast<std::uint32_t>(mesh.cabinTriangles.size());
            for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
                const rt::NavTriangle& tri = mesh.triangles[t];
                if (tri.element == found->second && tri.floor == f &&
                    tri.surfaceClass == static_cast<std::uint8_t>(SurfaceClass::Elevator))
                    mesh.cabinTriangles.push_back(t);
            }
            stop.cabinCount = static_cast<std::uint32_t>(mesh.cabinTriangles.size()) - stop.firstCabin;
            if (stop.cabinCount == 0)
                mesh.diagnostics.push_back({Severity::Warning, "navmesh-elevator-stop-empty", elevator.id, "", 0, 0,
                                            "elevator '" + elevator.id + "' has no cabin triangles on floor '" + mesh.floorIds[f] + "'", ""});
            mesh.elevatorStops.push_back(stop);
        }
    }

    // Every stair that reached its floors in the surface must join both in the mesh.
    for (const CrossJoint& cross : crossJoints) {
        bool shared = false;
        for (std::uint32_t t = 0; t < mesh.triangles.size() && !shared; ++t) {
            const rt::NavTriangle& tri = mesh.triangles[t];
            if (mesh.elementIds[tri.element] != cross.joint->elementId) continue;
            for (std::int32_t n : tri.neighbour)
                if (n >= 0 && mesh.triangles[static_cast<std::size_t>(n)].floor == cross.otherFloor &&
                    mesh.elementIds[mesh.triangles[static_cast<std::size_t>(n)].element] != cross.joint->elementId)
                    shared = true;
        }
        if (!shared)
            mesh.diagnostics.push_back({Severity::Warning, "navmesh-stair-unjoined", cross.joint->elementId, "", 0, 0,
                                        "stair '" + cross.joint->elementId + "' shares no mesh edge with floor '" + cross.joint->floorId + "'",
                                        "check the stair's end height and that the floor reaches its end"});
    }
    return mesh;
}

}  // namespace libfloor
