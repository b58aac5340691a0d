floor_component(model
    SOURCES
        building.cpp
        diagnostics.cpp
        enum_names.cpp
        georeference.cpp
        ids.cpp
        references.cpp)
