find_package(CGAL REQUIRED)

floor_component(validate
    SOURCES
        validate.cpp
        validation_rules.cpp
        diagnostic_sink.cpp
        file_order.cpp
        validation_context.cpp
        hardware_address.cpp
        polygon_checks.cpp
        polygon_simplicity.cpp
        check_ids.cpp
        check_floors.cpp
        check_walls.cpp
        check_stairs.cpp
        check_elevators.cpp
        check_radio.cpp
        check_measurements.cpp
        check_georeference.cpp
        input_limits.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS CGAL::CGAL)
