floor_component(plan
    SOURCES
        accuracy_map.cpp
        accuracy_svg.cpp
        device_placement.cpp
        plan_picture.cpp
        survey_plan.cpp
        survey_svg.cpp
    DEPENDS libfloor::model libfloor::runtime
    PRIVATE_DEPENDS libfloor::wifi libfloor::io)
