floor_add_test(test_import
    SOURCES test_ilc_layout_import.cpp test_ilc_walk_import.cpp test_ilc_site1.cpp
    LIBS libfloor::import libfloor::runtime)
# The real-data test also checks that the imported site validates, once the validator is there.
if(TARGET libfloor::validate)
    target_link_libraries(test_import PRIVATE libfloor::validate)
    target_compile_definitions(test_import PRIVATE FLOOR_HAVE_VALIDATE=1)
endif()
