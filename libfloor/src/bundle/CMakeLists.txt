floor_component(bundle
    SOURCES
        bundle_writer.cpp
    DEPENDS libfloor::model libfloor::runtime)
