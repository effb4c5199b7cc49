configure_file(core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)

add_library(sph
  core/error.cpp
  core/memory.cpp
  core/rotation.cpp
  core/scratch_arena.cpp
  case/xml_doc.cpp
  case/case_schema.cpp
  case/case_reader.cpp
  case/parameter_table.cpp
  case/constants.cpp
  case/case_writer.cpp
  io/atomic_file.cpp
  neighbour/cell_grid.cpp
  neighbour/cell_list.cpp
  # sampling: SPH interpolation at points, the free surface along a line, the particle
  # measures (maxz, the fluid beyond a section)
  sampling/point_sampler.cpp
  sampling/free_surface.cpp
  sampling/particle_measures.cpp
  # io: particle files
  io/hdf5_util.cpp
  io/particle_arrays.cpp
  io/particle_file.cpp
  io/part_names.cpp
  # io: the excluded-particle table (parts/excluded.h5, the checkpoint's group)
  io/excluded_file.cpp
)
target_include_directories(sph PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sph
  PUBLIC tinyxml2::tinyxml2 Breakwater::hdf5 MPI::MPI_CXX OpenMP::OpenMP_CXX
  PRIVATE breakwater_options)
add_library(Breakwater::sph ALIAS sph)
# Interpolation sums are the same bits wherever they are compiled (the brute-force reference of
# the tests too): no fused multiply-adds chosen by the optimiser.
set_source_files_properties(sampling/point_sampler.cpp sampling/free_surface.cpp
                            sampling/particle_measures.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# VTK XML output (vtp_writer), for the tools that write VTK.
add_library(sph_vtk vtk/vtp_writer.cpp vtk/pvd_file.cpp)
target_link_libraries(sph_vtk PUBLIC sph VTK::CommonCore VTK::CommonDataModel VTK::IOXML PRIVATE breakwater_options)
add_library(Breakwater::sph_vtk ALIAS sph_vtk)
