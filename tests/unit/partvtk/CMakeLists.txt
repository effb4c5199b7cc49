breakwater_add_test(test_partvtk
                    SOURCES test_selection.cpp test_part_series.cpp test_convert.cpp
                            test_convert_errors.cpp test_bodies.cpp
                    LIBS partvtk_core tinyxml2::tinyxml2 LABELS partvtk)
