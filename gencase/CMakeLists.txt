add_library(gencase_core
  node_grid.cpp
  transform.cpp
  shapes.cpp
  fill.cpp
  mainlist.cpp
  particles.cpp
  shape_vtk.cpp
  generate.cpp
  normals.cpp
  floating_bodies.cpp
  # geometry: STL meshes
  stl_mesh.cpp
  stl_mesh_query.cpp
)
target_include_directories(gencase_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gencase_core
  PUBLIC Breakwater::sph Breakwater::sph_vtk CGAL::CGAL VTK::CommonCore VTK::CommonDataModel
  PRIVATE breakwater_options)

add_executable(gencase main.cpp)
target_link_libraries(gencase PRIVATE gencase_core CLI11::CLI11 breakwater_options)
install(TARGETS gencase)
