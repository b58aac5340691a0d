floor_component(generate
    SOURCES
        building_generator.cpp
        seeded_random.cpp
        survey_model.cpp
        survey_synthesizer.cpp
        walkable_area.cpp
    DEPENDS libfloor::model)
