breakwater_add_test(test_measuretool SOURCES test_measuretool_input.cpp
                    LIBS measuretool_core LABELS measuretool)
breakwater_add_test(test_measuretool_grid SOURCES test_grid.cpp
                    LIBS measuretool_core VTK::IOXML VTK::CommonDataModel LABELS measuretool)
