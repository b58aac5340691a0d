// SPDX-License-Identifier: Apache-2.0
// Bundle: a .floorbundle opened (checked and decoded by the runtime's MapBundle), its floors,
// rooms and points of interest, navigation mesh and access points, as Python objects and
// NumPy arrays (copies: a NumPy array outlives nothing it points into).

#include "bindings.hpp"
#include "opened_bundle.hpp"

#include <libfloor_rt/status.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <stdexcept>

namespace py = pybind11;

namespace libfloor::rt::python {

namespace {

struct BundleError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <typename T>
py::array_t<T> matrix(std::size_t rows, std::size_t columns) {
    return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
}

py::array_t<double> outlineOf(const std::vector<std::pair<float, float>>& points) {
    auto out = matrix<double>(points.size(), 2);
    auto view = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < points.size(); ++i) {
        view(i, 0) = points[i].first;
        view(i, 1) = points[i].second;
    }
    return out;
}

py::dict floorOf(const BundleFloor& f, std::size_t index) {
    py::dict d;
    d["index"] = index;
    d["id"] = f.id;
    d["name"] = f.name;
    d["elevation"] = f.elevation;
    d["height"] = f.height;
    return d;
}

py::dict placeOf(const BundlePlace& p) {
    py::dict d;
    d["id"] = p.id;
    d["name"] = p.name;
    d["is_room"] = p.isRoom;
    d["category"] = p.category;
    d["floor"] = p.floor;
    d["x"] = p.x;
    d["y"] = p.y;
    d["z"] = p.z;
    d["outline"] = outlineOf(p.outline);
    d["walkable"] = p.walkable;
    d["restricted"] = p.restricted;
    return d;
}

const char* elementKindName(NavElementKind kind) {
    switch (kind) {
        case NavElementKind::Floor: return "floor";
        case NavElementKind::Room: return "room";
        case NavElementKind::Door: return "door";
        case NavElementKind::Stair: return "stair";
        case NavElementKind::Escalator: return "escalator";
        case NavElementKind::Ramp: return "ramp";
        case NavElementKind::Elevator: return "elevator";
        case NavElementKind::Outdoor: return "outdoor";
        case NavElementKind::Other: break;
    }
    return "other";
}

}  // namespace

std::shared_ptr<OpenedBundle> openBundle(const std::string& path) {
    auto opened = std::make_shared<OpenedBundle>();
    opened->path = path;
    if (opened->file.open(path) != Status::Ok) throw BundleError(path + ": cannot read the file");
    if (const Status s = opened->bundle.open(opened->file.bytes()); s != Status::Ok)
        throw BundleError(path + ": " + std::string(toString(s)) + ": " + opened->bundle.detail());
    opened->map = localizerMapOf(opened->bundle);
    if (const std::string problem = checkLocalizerMap(opened->map); !problem.empty())
        throw BundleError(path + ": the localizer cannot use this map: " + problem);
    return opened;
}

void bindBundle(py::module_& m) {
    py::register_exception<BundleError>(m, "BundleError", PyExc_ValueError);

    using Handle = std::shared_ptr<OpenedBundle>;
    py::class_<OpenedBundle, Handle>(m, "Bundle",
                                     "A map bundle (*.floorbundle), opened and checked; raises BundleError naming "
                                     "the file and the damaged chunk")
        .def(py::init(&openBundle), py::arg("path"))
        .def_readonly("path", &OpenedBundle::path)
        .def_property_readonly("building_id", [](const OpenedBundle& b) { return b.bundle.metadata().buildingId; })
        .def_property_readonly("building_name", [](const OpenedBundle& b) { return b.bundle.metadata().buildingName; })
        .def_property_readonly("north_angle_deg", [](const OpenedBundle& b) { return b.bundle.metadata().northAngleDeg; })
        .def_property_readonly("floors",
                               [](const OpenedBundle& b) {
                                   py::list out;
                                   const auto& floors = b.bundle.metadata().floors;
                                   for (std::size_t i = 0; i < floors.size(); ++i) out.append(floorOf(floors[i], i));
                                   return out;
                               },
                               "Floors in bundle order (the floor index everywhere): dicts of index, id, name, "
                               "elevation, height")
        .def("floor_index", [](const OpenedBundle& b, const std::string& idOrName) { return b.bundle.floorIndex(idOrName); },
             py::arg("id_or_name"), "The floor's index by id or name, -1 when there is none")
        .def_property_readonly("places",
                               [](const OpenedBundle& b) {
                                   py::list out;
                                   for (const BundlePlace& p : b.bundle.places()) out.append(placeOf(p));
                                   return out;
                               },
                               "Rooms and points of interest: dicts of id, name, is_room, category, floor, x, y, z, "
                               "outline (n x 2 array, rooms only), walkable, restricted")
        .def_property_readonly("rooms",
                               [](const OpenedBundle& b) {
                                   py::list out;
                                   for (const BundlePlace& p : b.bundle.places())
                                       if (p.isRoom) out.append(placeOf(p));
                                   return out;
                               },
                               "The places that are rooms")
        .def_property_readonly("mesh_vertices",
                               [](const OpenedBundle& b) {
                                   const auto& v = b.bundle.navMesh().vertices;
                                   auto out = matrix<float>(v.size(), 3);
                                   if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), v.size_bytes());
                                   return out;
                               },
                               "Navigation-mesh vertices, n x 3 float32 (x, y, z absolute, metres)")
        .def_property_readonly("mesh_triangles",
                               [](const OpenedBundle& b) {
                                   const auto& t = b.bundle.navMesh().triangles;
                                   auto out = matrix<std::uint32_t>(t.size(), 3);
                                   auto view = out.mutable_unchecked<2>();
                                   for (std::size_t i = 0; i < t.size(); ++i)
                                       for (int k = 0; k < 3; ++k) view(i, k) = t[i].v[k];
                                   return out;
                               },
                               "Navigation-mesh triangles, m x 3 uint32 vertex indices")
        .def_property_readonly("mesh_triangle_floors",
                               [](const OpenedBundle& b) {
                                   const auto& t = b.bundle.navMesh().triangles;
                                   py::array_t<std::uint16_t> out(static_cast<py::ssize_t>(t.size()));
                                   auto view = out.mutable_unchecked<1>();
                                   for (std::size_t i = 0; i < t.size(); ++i) view(i) = t[i].floor;
                                   return out;
                               },
                               "The floor index of each triangle (stairs: their lower floor)")
        .def_property_readonly("mesh_triangle_elements",
                               [](const OpenedBundle& b) {
                                   const auto& t = b.bundle.navMesh().triangles;
                                   py::array_t<std::uint32_t> out(static_cast<py::ssize_t>(t.size()));
                                   auto view = out.mutable_unchecked<1>();
                                   for (std::size_t i = 0; i < t.size(); ++i) view(i) = t[i].element;
                                   return out;
                               },
                               "Index into `elements` of each triangle")
        .def_property_readonly("elements",
                               [](const OpenedBundle& b) {
                                   py::list out;
                                   for (const NavElement& e : b.bundle.navElements()) {
                                       py::dict d;
                                       d["id"] = e.id;
                                       d["kind"] = elementKindName(e.kind);
                                       d["restricted"] = e.restricted;
                                       d["door_width"] = e.doorWidth;
                                       out.append(d);
                                   }
                                   return out;
                               },
                               "The source elements the mesh triangles lie on: dicts of id, kind, restricted, door_width")
        .def_property_readonly("access_points",
                               [](const OpenedBundle& b) {
                                   py::list out;
                                   for (const BundleAccessPoint& a : b.bundle.accessPoints()) {
                                       py::dict d;
                                       d["id"] = a.id;
                                       d["bssids"] = a.bssids;
                                       d["model"] = a.model;
                                       d["has_position"] = a.hasPosition;
                                       d["x"] = a.x;
                                       d["y"] = a.y;
                                       d["z"] = a.z;
                                       d["floor"] = a.floor;
                                       out.append(d);
                                   }
                                   return out;
                               })
        .def_property_readonly("has_grid", [](const OpenedBundle& b) { return b.bundle.hasNavGrid(); })
        .def("__repr__", [](const OpenedBundle& b) {
            return "<libfloor_rt.Bundle " + b.bundle.metadata().buildingId + " (" +
                   std::to_string(b.bundle.metadata().floors.size()) + " floors) from " + b.path + ">";
        });
}

}  // namespace libfloor::rt::python
