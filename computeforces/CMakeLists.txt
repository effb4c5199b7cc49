# computeforces: loads on boundaries from saved parts, with the solver's pair loop
# (solver_core) and measuretool's part selection and plots.
add_library(computeforces_core force_run.cpp)
target_include_directories(computeforces_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(computeforces_core
  PUBLIC solver_core measuretool_core
  PRIVATE Breakwater::sph_vtk VTK::CommonCore VTK::CommonDataModel breakwater_options)
target_compile_options(computeforces_core PRIVATE -fno-trapping-math)

add_executable(computeforces main.cpp)
target_link_libraries(computeforces PRIVATE computeforces_core CLI11::CLI11 breakwater_options)
install(TARGETS computeforces)
