// SPDX-License-Identifier: Apache-2.0
// Router for Python: routes on a bundle's navigation mesh between points or places given as
// floor-localize route takes them ("X,Y,FLOOR", or a room's or point of interest's name or id).

#include "bindings.hpp"
#include "opened_bundle.hpp"

#include <libfloor_rt/routing/route_instructions.hpp>
#include <libfloor_rt/routing/route_places.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <variant>

namespace py = pybind11;

namespace libfloor::rt::python {

namespace {

// An endpoint from Python: (x, y, floor index) or a text resolveRouteEndpoint() understands.
using EndpointArg = std::variant<std::tuple<double, double, int>, std::string>;

class PyRouter {
public:
    explicit PyRouter(std::shared_ptr<const OpenedBundle> bundle)
        : m_bundle(std::move(bundle)), m_router(Router::fromBundle(m_bundle->bundle)) {
        if (!m_router.mapError().empty()) throw py::value_error(m_bundle->path + ": " + m_router.mapError());
    }

    py::dict route(const EndpointArg& from, const EndpointArg& to, const std::string& profileName,
                   const std::vector<std::string>& closed, bool allowRestricted) const {
        const auto profile = routeProfileFromName(profileName);
        if (!profile) throw py::value_error("profile '" + profileName + "': default, step-free or avoid-escalators");
        std::string destinationName;
        RouteQuery query;
        query.from = endpointOf(from, "from", nullptr);
        query.to = endpointOf(to, "to", &destinationName);
        query.profile = *profile;
        query.closedElements = closed;
        query.allowRestricted = allowRestricted;
        RouteResult result;
        {
            py::gil_scoped_release release;
            result = m_router.route(query);
        }

        py::dict out;
        out["status"] = std::string(toString(result.status));
        out["message"] = result.message;
        out["length_m"] = result.length;
        out["time_s"] = result.time;
        py::array_t<double> points({static_cast<py::ssize_t>(result.points.size()), py::ssize_t{4}});
        auto p = points.mutable_unchecked<2>();
        py::list moves;
        for (std::size_t i = 0; i < result.points.size(); ++i) {
            const RoutePoint& r = result.points[i];
            p(i, 0) = r.x;
            p(i, 1) = r.y;
            p(i, 2) = r.z;
            p(i, 3) = r.floor;
            moves.append(std::string(toString(r.move)));
        }
        out["points"] = points;
        out["moves"] = moves;
        py::list instructions;
        if (result.ok())
            for (const RouteInstruction& i : describeRoute(m_router, result, m_bundle->bundle.places(), destinationName))
                instructions.append(i.text);
        out["instructions"] = instructions;
        return out;
    }

private:
    RouteEndpoint endpointOf(const EndpointArg& arg, const char* which, std::string* placeName) const {
        if (const auto* point = std::get_if<std::tuple<double, double, int>>(&arg))
            return {std::get<0>(*point), std::get<1>(*point), std::get<2>(*point), std::nullopt};
        const auto& text = std::get<std::string>(arg);
        const ResolvedEndpoint resolved =
            resolveRouteEndpoint(text, m_bundle->bundle.places(), m_bundle->bundle.metadata().floors);
        if (!resolved.ok) throw py::value_error(std::string(which) + " '" + text + "': " + resolved.message);
        if (placeName != nullptr && resolved.place != nullptr) *placeName = resolved.place->name;
        return resolved.endpoint;
    }

    std::shared_ptr<const OpenedBundle> m_bundle;  // the mesh the router views
    Router m_router;
};

}  // namespace

void bindRouting(py::module_& m) {
    py::class_<PyRouter>(m, "Router", "Routes on a bundle's navigation mesh")
        .def(py::init([](std::shared_ptr<OpenedBundle> bundle) { return std::make_unique<PyRouter>(std::move(bundle)); }),
             py::arg("bundle"))
        .def("route", &PyRouter::route, py::arg("start"), py::arg("destination"), py::kw_only(), py::arg("profile") = "default",
             py::arg("closed") = std::vector<std::string>{}, py::arg("allow_restricted") = false,
             "start, destination: (x, y, floor index) or a text floor-localize route takes ('12,7.5,F1', a room's name "
             "or id). A dict of status ('ok' or why not), message, length_m, time_s, points (n x 4: x, y, z, floor), "
             "moves (how each stretch is travelled) and instructions; ValueError for an endpoint it cannot read");
}

}  // namespace libfloor::rt::python
