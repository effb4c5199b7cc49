# partvtk: HDF5 parts -> VTK XML poly data for ParaView (docs/FORMATS.md, "partvtk").
add_library(partvtk_core STATIC
  selection.cpp
  part_series.cpp
  vtp_file.cpp
  bodies.cpp
  convert.cpp
  progress_display.cpp
)
target_include_directories(partvtk_core PUBLIC ${PROJECT_SOURCE_DIR})
# Only the VTK modules used: arrays and vtkPoints (CommonCore), vtkPolyData and vtkCellArray
# (CommonDataModel), vtkXMLPolyDataWriter (IOXML).
target_link_libraries(partvtk_core
  PUBLIC Breakwater::sph Breakwater::sph_vtk VTK::CommonCore VTK::CommonDataModel VTK::IOXML OpenMP::OpenMP_CXX
  PRIVATE breakwater_options)

add_executable(partvtk main.cpp)
target_link_libraries(partvtk PRIVATE partvtk_core CLI11::CLI11 breakwater_options)
install(TARGETS partvtk)
