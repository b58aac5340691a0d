floor_add_test(test_model
    SOURCES test_ids.cpp test_references.cpp test_enum_names.cpp test_diagnostics.cpp test_georeference.cpp
    LIBS libfloor::model)
