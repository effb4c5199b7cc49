# The plotting script, built into the tool as a string (measuretool/plot_series.py stays the
# source to edit; it runs on its own too).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_series.py PLOT_SCRIPT)
configure_file(plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/measuretool/plot_script.hpp
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot_series.py)

add_library(measuretool_core
  points_input.cpp
  measure_options.cpp
  part_list.cpp
  particle_subset.cpp
  measure_run.cpp
  # outputs
  csv_output.cpp
  vtk_output.cpp
  grid_output.cpp
  wall_sensors.cpp
  plot.cpp
)
target_include_directories(measuretool_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(measuretool_core
  PUBLIC Breakwater::sph
  PRIVATE Breakwater::sph_vtk VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML
          breakwater_options)

add_executable(measuretool main.cpp)
target_link_libraries(measuretool PRIVATE measuretool_core CLI11::CLI11 breakwater_options)
install(TARGETS measuretool)
