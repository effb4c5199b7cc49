# The solver under mpiexec: same parts for any number of ranks, restart at another rank count,
# a failing rank, and the exchange functions (migration, halo, redistribution) at 1-4 ranks.
set(mpi_case_dir ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(mpi_tools ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:gencase> $<TARGET_FILE:solver>)

# Same parts for each rank count in COUNTS as for one rank (solver_ranks.sh), and a restart at
# another rank count (solver_restart_ranks.sh); each joins the list the properties below go to.
set(mpi_solver_tests)
function(mpi_ranks_test name def work counts tolerance interval)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/solver_ranks.sh ${mpi_tools} ${mpi_case_dir}/${def}
                                ${CMAKE_CURRENT_BINARY_DIR}/${work} "${counts}" ${tolerance} ${interval} ${ARGN})
  set(mpi_solver_tests ${mpi_solver_tests} ${name} PARENT_SCOPE)
endfunction()
function(mpi_restart_test name def work from to tmax)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/solver_restart_ranks.sh ${mpi_tools}
                                ${mpi_case_dir}/${def} ${CMAKE_CURRENT_BINARY_DIR}/${work} ${from} ${to} ${tmax})
  set(mpi_solver_tests ${mpi_solver_tests} ${name} PARENT_SCOPE)
endfunction()

mpi_ranks_test(mpi_solver_ranks_2d dambreak2d_mpi_Def.xml ranks_2d "2 3 4" 1.01 5)
mpi_ranks_test(mpi_solver_ranks_3d dambreak3d_mpi_Def.xml ranks_3d "2 3 4" 1.0 1)
# Particles excluded on every rank: the excluded table too must be the same.
mpi_ranks_test(mpi_solver_ranks_exclusions dambreak2d_exclusions_Def.xml ranks_exclusions "2 3" 1.01 5)
# Moving boundaries (a piston wavemaker), damping and gauges across ranks.
mpi_ranks_test(mpi_solver_ranks_waves waveflume_mpi_Def.xml ranks_waves "2 4" 1.0 20)
# Blocks weighed by their measured cost instead of their particle count.
mpi_ranks_test(mpi_solver_ranks_cost dambreak3d_mpi_Def.xml ranks_cost "3" 1.01 5)
set_tests_properties(mpi_solver_ranks_cost PROPERTIES ENVIRONMENT "SOLVER_OPTIONS=--balance-weight cost")
# The network path instead of shared memory.
mpi_ranks_test(mpi_solver_ranks_tcp dambreak2d_mpi_Def.xml ranks_tcp "3" 1.01 5 --mca btl tcp,self)
# mDBC: ghost nodes need the halo before the loop, and the corrected densities go out again.
mpi_ranks_test(mpi_solver_ranks_mdbc_2d dambreak2d_mdbc_mpi_Def.xml ranks_mdbc_2d "2 3" 1.01 5)
mpi_ranks_test(mpi_solver_ranks_mdbc_3d dambreak3d_mdbc_mpi_Def.xml ranks_mdbc_3d "2 4" 1.0 1)
mpi_ranks_test(mpi_solver_ranks_mdbc_waves waveflume_mdbc_mpi_Def.xml ranks_mdbc_waves "2 3" 1.0 20)
# SlipMode 2: the boundary velocities come from the fluid too, and go out with the refresh.
mpi_ranks_test(mpi_solver_ranks_noslip_waves waveflume_noslip_mpi_Def.xml ranks_noslip_waves "2 3" 1.0 20)
# The no-penetration condition reads the halo's walls and their normals; it must have acted.
mpi_ranks_test(mpi_solver_ranks_nopen dambreak2d_nopen_mpi_Def.xml ranks_nopen "2 3" 1.01 5)
mpi_restart_test(mpi_solver_restart_mdbc_2_to_3 dambreak2d_mdbc_mpi_Def.xml restart_mdbc 2 3 0.1)
mpi_restart_test(mpi_solver_restart_2_to_3 dambreak2d_mpi_Def.xml restart 2 3 0.1)
# Laminar + SPS viscosity: the stress is state (halo, migration, checkpoint).
mpi_ranks_test(mpi_solver_ranks_sps dambreak2d_sps_mpi_Def.xml ranks_sps "2 3" 1.01 5)
# Particle shifting: its sums run over the halo's fluid and walls (Shifting 3), and the halo's
# walls stop it (Shifting 1); it must have moved particles.
mpi_ranks_test(mpi_solver_ranks_shift dambreak2d_shift_mpi_Def.xml ranks_shift "2 3" 1.01 5)
mpi_ranks_test(mpi_solver_ranks_shift_nobound dambreak2d_shift_nobound_mpi_Def.xml ranks_shift_nobound "3" 1.01 5)
set_tests_properties(mpi_solver_ranks_shift mpi_solver_ranks_shift_nobound PROPERTIES ENVIRONMENT "EXPECT_POSITIVE=shift_moved")
mpi_restart_test(mpi_solver_restart_sps_2_to_3 dambreak2d_sps_mpi_Def.xml restart_sps 2 3 0.1)
# Floating bodies: their particles cross subdomains, their force and torque are summed on a
# fixed-point grid (the same bits for any partition), their state is in the checkpoint; in 3D
# with mDBC (the normals turn with the body), Verlet, a spin about a non-principal axis and a
# masked rotation.
mpi_ranks_test(mpi_solver_ranks_floating_2d floating2d_mpi_Def.xml ranks_floating_2d "2 3" 1.01 5)
mpi_ranks_test(mpi_solver_ranks_floating_3d floating3d_mdbc_mpi_Def.xml ranks_floating_3d "2 3" 1.01 5)
mpi_restart_test(mpi_solver_restart_floating_2_to_3 floating2d_mpi_Def.xml restart_floating 2 3 0.1)
# DEM contact (RigidAlgorithm 2): the contacts with the halo's walls (their normals carried)
# and bodies, their counts and sums reduced over the ranks, the step they limit.
mpi_ranks_test(mpi_solver_ranks_floating_dem floating2d_dem_mpi_Def.xml ranks_floating_dem "2 3" 1.01 5)
mpi_restart_test(mpi_solver_restart_floating_dem_3_to_2 floating2d_dem_mpi_Def.xml restart_floating_dem 3 2 0.1)
# A field declared in one line of the schema (the trace field) through sort, migration, halo,
# refresh, restart at another rank count and the parts; mDBC's normals travel in the halo too.
add_test(NAME mpi_solver_trace_field
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/solver_trace_field.sh ${mpi_tools}
                 ${mpi_case_dir}/dambreak2d_nopen_mpi_Def.xml ${CMAKE_CURRENT_BINARY_DIR}/trace_field 0.06)
set(mpi_solver_tests ${mpi_solver_tests} mpi_solver_trace_field)
add_test(NAME mpi_solver_rank_failure
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/solver_rank_failure.sh ${mpi_tools}
                 ${mpi_case_dir}/dambreak2d_mpi_Def.xml ${CMAKE_CURRENT_BINARY_DIR}/failure)
set_tests_properties(mpi_solver_ranks_nopen PROPERTIES ENVIRONMENT "EXPECT_POSITIVE=no_penetration")
set_tests_properties(${mpi_solver_tests} mpi_solver_rank_failure
                     PROPERTIES LABELS "mpi" TIMEOUT 600 PROCESSORS 2)

add_executable(test_mpi_exchange test_mpi_exchange.cpp)
target_include_directories(test_mpi_exchange PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_mpi_exchange PRIVATE solver_core GTest::gtest MPI::MPI_CXX breakwater_options)
foreach(n 1 2 3 4)
  add_test(NAME mpi_exchange_np${n}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe --allow-run-as-root
                   $<TARGET_FILE:test_mpi_exchange>)
  set_tests_properties(mpi_exchange_np${n} PROPERTIES LABELS "mpi" TIMEOUT 120 PROCESSORS ${n})
endforeach()
