# The solver's code as a library, so that the unit tests link what the solver runs.
add_subdirectory(motion)  # solver_motion: prescribed motion, wave paddles, damping
add_library(solver_core STATIC
  state/particle_state.cpp
  state/trace_field.cpp
  physics/interactor.cpp
  physics/materials.cpp
  physics/interactor_shift.cpp
  physics/mdbc.cpp
  physics/shifting.cpp
  integrate/integrators.cpp
  floating/rigid_body.cpp
  floating/contact.cpp
  run/simulation.cpp
  run/run.cpp
  run/run_summary.cpp
  run/exclusion.cpp
  # the step modules: one feature each (solver/run/step_module.hpp)
  modules/modules.cpp
  modules/fault.cpp
  modules/mdbc.cpp
  modules/sps.cpp
  modules/trace.cpp
  modules/gauges.cpp
  modules/shifting.cpp
  modules/motion.cpp
  modules/floating.cpp
  modules/damping.cpp
  modules/exclusion.cpp
  modules/balance.cpp
  # parallel: decomposition (Zoltan HSFC), migration, halo, redistribution by id
  parallel/decomposition.cpp
  parallel/exchange.cpp
  parallel/ranks.cpp
  parallel/load_balancer.cpp
  parallel/pass_executor.cpp
  # gauges: swl and velocity gauges during the run (libsph/sampling)
  gauges/gauges.cpp
  gauges/wall_loads.cpp
  # output: parts, parts.xdmf, excluded.h5 (its table: libsph io/excluded_file), checkpoint,
  # run.log, run.json, progress
  output/part_writer.cpp
  output/checkpoint.cpp
  output/run_report.cpp
)
target_include_directories(solver_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solver_core
  PUBLIC Breakwater::sph Breakwater::zoltan solver_motion
  PRIVATE breakwater_options)
# Floating-point operations raise no trap that the solver looks at. Without this the compiler
# may not compute both sides of a select where one side divides (the kernel's inner and outer
# branch), so where the processor has no masked arithmetic (AVX2) the pair loop stays scalar.
# It changes no result: the arithmetic is the same IEEE arithmetic. Kept to the solver: gencase
# uses CGAL, whose interval arithmetic switches the rounding mode (-frounding-math).
target_compile_options(solver_core PRIVATE -fno-trapping-math)

add_executable(solver main.cpp)
target_link_libraries(solver PRIVATE solver_core CLI11::CLI11 breakwater_options)
install(TARGETS solver)
