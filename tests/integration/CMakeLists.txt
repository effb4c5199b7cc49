# Whole-pipeline checks of the example cases: each generates, with the particle counts it must
# give (dambreak3d is GenCase's own count for DualSPHysics's CaseDambreak).
set(case_counts
  "dambreak2d 23321 20000"
  "dambreak3d 171496 128310"
  "spheric_test2 178400 83692"
  "still_water_2d 5691 4950"
  "still_water_3d 18160 8640"
  "stokes_layer2d 1559 1010"
  "waveflume2d 6075 4860"
  "breakwater2d 5954 2475"
  "floating_box2d 3798 2886")
foreach(entry ${case_counts})
  separate_arguments(fields UNIX_COMMAND "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 total)
  list(GET fields 2 fluid)
  add_test(NAME gencase_case_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gencase_case.sh $<TARGET_FILE:gencase>
                   ${PROJECT_SOURCE_DIR}/cases/${name}/${name}_Def.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/runs/${name} ${total} ${fluid})
  set_tests_properties(gencase_case_${name} PROPERTIES LABELS "integration" TIMEOUT 300)
endforeach()

add_test(NAME gencase_cli_help COMMAND $<TARGET_FILE:gencase> --help)
set_tests_properties(gencase_cli_help PROPERTIES LABELS "integration"
                     PASS_REGULAR_EXPRESSION "CASE.*OUTDIR")
# A bad case exits non-zero with one message naming the file and line.
add_test(NAME gencase_cli_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gencase_bad_input.sh $<TARGET_FILE:gencase>
                 ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
set_tests_properties(gencase_cli_bad_input PROPERTIES LABELS "integration")

# partvtk: the whole pipeline read back through VTK, and bad input.
add_executable(partvtk_check partvtk_check.cpp)
target_link_libraries(partvtk_check PRIVATE partvtk_core tinyxml2::tinyxml2 breakwater_options)
add_test(NAME partvtk_pipeline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/partvtk_pipeline.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:solver> $<TARGET_FILE:partvtk> $<TARGET_FILE:partvtk_check>
                 ${PROJECT_SOURCE_DIR}/tests/mpi_solver/cases/dambreak2d_exclusions_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/partvtk_pipeline)
add_test(NAME partvtk_cli_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/partvtk_bad_input.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:partvtk>
                 ${PROJECT_SOURCE_DIR}/tests/mpi_solver/cases/dambreak2d_mpi_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/partvtk_bad_input)
set_tests_properties(partvtk_pipeline partvtk_cli_bad_input PROPERTIES LABELS "integration;partvtk"
                     TIMEOUT 300)

# measuretool: still water through the whole pipeline (level, front, pressure against the
# particles), and bad input.
add_test(NAME measuretool_still_water
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/measuretool_still_water.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:solver> $<TARGET_FILE:measuretool>
                 ${PROJECT_SOURCE_DIR}/cases/still_water_2d/still_water_2d_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/measuretool_still_water)
add_test(NAME measuretool_cli_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/measuretool_bad_input.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:measuretool>
                 ${PROJECT_SOURCE_DIR}/cases/still_water_2d/still_water_2d_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/measuretool_bad_input)
add_test(NAME measuretool_cli_help COMMAND $<TARGET_FILE:measuretool> --help)
set_tests_properties(measuretool_cli_help PROPERTIES LABELS "integration;measuretool"
                     PASS_REGULAR_EXPRESSION "RUNDIR.*--points.*--swl")
set_tests_properties(measuretool_still_water measuretool_cli_bad_input PROPERTIES
                     LABELS "integration;measuretool" TIMEOUT 300)
# The solver's gauges give measuretool's numbers on the same parts.
add_test(NAME solver_gauges_vs_measuretool
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gauges_vs_measuretool.sh $<TARGET_FILE:gencase> $<TARGET_FILE:solver>
                 $<TARGET_FILE:measuretool> ${PROJECT_SOURCE_DIR}/tests/mpi_solver/cases/dambreak2d_mpi_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/gauges_vs_measuretool)
set_tests_properties(solver_gauges_vs_measuretool PROPERTIES LABELS "integration" TIMEOUT 300)
# The solver's force gauges give computeforces's numbers on the same parts (DBC, mDBC with the
# no-penetration condition, a moving paddle, a floating body, shifting), computeforces refuses
# laminar + SPS, the still tank's walls hold the hydrostatic loads (DBC and mDBC), and
# measuretool's wall sensors read its hydrostatic pressure.
set(force_cases ${PROJECT_SOURCE_DIR}/tests/mpi_solver/cases)
add_test(NAME solver_force_gauges_vs_computeforces
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/force_gauges.py $<TARGET_FILE:gencase>
                 $<TARGET_FILE:solver> $<TARGET_FILE:computeforces> $<TARGET_FILE:measuretool>
                 ${CMAKE_CURRENT_BINARY_DIR}/force_gauges
                 ${CMAKE_CURRENT_SOURCE_DIR}/force_tank2d_Def.xml ${force_cases}/dambreak2d_nopen_mpi_Def.xml
                 ${force_cases}/waveflume_mpi_Def.xml ${force_cases}/floating2d_mpi_Def.xml
                 ${force_cases}/dambreak2d_shift_mpi_Def.xml ${force_cases}/dambreak2d_sps_mpi_Def.xml)
add_test(NAME computeforces_cli_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/computeforces_bad_input.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:solver> $<TARGET_FILE:computeforces>
                 ${CMAKE_CURRENT_SOURCE_DIR}/force_tank2d_Def.xml ${CMAKE_CURRENT_BINARY_DIR}/computeforces_bad_input)
add_test(NAME computeforces_cli_help COMMAND $<TARGET_FILE:computeforces> --help)
set_tests_properties(computeforces_cli_help PROPERTIES LABELS "integration;computeforces"
                     PASS_REGULAR_EXPRESSION "RUNDIR.*--mkbound.*--point")
set_tests_properties(solver_force_gauges_vs_computeforces computeforces_cli_bad_input PROPERTIES
                     LABELS "integration;computeforces" TIMEOUT 300)
# The wave flume end to end at its coarse resolution (4 particles per wave height): the paddle's
# period must arrive at the gauge 1 m away (within 2 %: the period is set by the paddle; 100
# gauge samples per period), the height within 10 % (with the case's mDBC the waves arrive within
# 1.5 % at this resolution, 4.5-7.5 % low under DBC, docs/WAVES.md; the flap's transfer function
# in place of the piston's would make waves 43 % lower at this kd).
add_test(NAME waveflume2d_coarse
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/validation/waveflume.py
                 --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/waveflume2d_coarse/work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/waveflume2d_coarse/out
                 --tmax 4.5 --threads 2 --gauges level_x1 --t0 2.4 --t1 4.5
                 --h-tol 0.10 --t-tol 0.02 --kr-gauges none)
set_tests_properties(waveflume2d_coarse PROPERTIES LABELS "integration" TIMEOUT 900
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# The water stays in front of the wave flume's paddle under mDBC, piston and flap, at dp 0.015
# (a dp whose lattice leaves a node row under a paddle foot drawn 0.02 m above the bed): with
# such a slot the flap pumped water behind itself within 0.4 s and the piston within 0.8 s.
add_test(NAME waveflume2d_paddle_seal
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paddle_seal.py
                 --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/paddle_seal --dp 0.015 --tmax 1.0 --flap-tmax 2.5 --threads 2)
set_tests_properties(waveflume2d_paddle_seal PROPERTIES LABELS "integration" TIMEOUT 900
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# A time step that collapses to DtMin is announced in run.log when it happens.
add_test(NAME solver_dtmin_warning
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/solver_dtmin_warning.sh $<TARGET_FILE:gencase> $<TARGET_FILE:solver>
                 ${PROJECT_SOURCE_DIR}/tests/mpi_solver/cases/dambreak2d_mpi_Def.xml ${CMAKE_CURRENT_BINARY_DIR}/dtmin_warning)
set_tests_properties(solver_dtmin_warning PROPERTIES LABELS "integration" TIMEOUT 120)

# A floating box of relative density 0.5 (cases/floating_box2d) settles to its Archimedes draft:
# the short version of validation_floating_buoyancy_2d (2 s, the mean over the second second).
# The limit, dp / 2, is the resolution of the SPH free surface (docs/VALIDATION.md).
add_test(NAME floating_buoyancy_2d_short
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/validation/floating_buoyancy.py
                 --case ${PROJECT_SOURCE_DIR}/cases/floating_box2d/floating_box2d_Def.xml
                 --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver> --threads 2
                 --tmax 2 --window 1 --tol-dp 0.5 --rerun
                 --work ${CMAKE_CURRENT_BINARY_DIR}/floating_buoyancy_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/floating_buoyancy)
set_tests_properties(floating_buoyancy_2d_short PROPERTIES LABELS "integration" TIMEOUT 600
                     PROCESSORS 2 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# DEM contact of floating bodies in air (tests/validation/floating_contact.py, docs/VALIDATION.md,
# "Contact"): the first bounce's restitution within 0.03 of the materials' 0.5 (the model gives
# it for one contact; a face is many, sharing the mass); the slide's acceleration within 1 % of
# g (sin 30 - 0.3 cos 30) (the flat wall contact has no bumps; 1 % is the fit's scatter bound);
# the block on a 10 degree slope below 0.2 dp in 0.6 s (the damper's creep g sin dt M / m_t
# is 0.08 dp there; without friction it would slide 31 dp); the stack's centres within 0.01 dp
# of where they settled.
set(contact_checks "bounce bounce 0.03" "bounce_verlet bounce 0.03" "slide slide 0.01" "stick stick 0.2"
                   "stack rest 0.01")
foreach(entry ${contact_checks})
  separate_arguments(fields UNIX_COMMAND "${entry}")
  list(GET fields 0 case)
  list(GET fields 1 scenario)
  list(GET fields 2 tol)
  add_test(NAME floating_contact_${case}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/validation/floating_contact.py
                   --case ${PROJECT_SOURCE_DIR}/tests/validation/cases/contact_${case}2d_Def.xml
                   --scenario ${scenario} --tol ${tol} --rerun
                   --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver> --threads 2
                   --work ${CMAKE_CURRENT_BINARY_DIR}/floating_contact_work
                   --out ${CMAKE_CURRENT_BINARY_DIR}/floating_contact)
  set_tests_properties(floating_contact_${case} PROPERTIES LABELS "integration" TIMEOUT 600
                       PROCESSORS 2 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()
add_test(NAME floating_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/floating_bad_input.sh $<TARGET_FILE:gencase> $<TARGET_FILE:solver>
                 ${PROJECT_SOURCE_DIR}/tests/validation/cases/contact_bounce2d_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/floating_bad_input)
set_tests_properties(floating_bad_input PROPERTIES LABELS "integration" TIMEOUT 300)
add_test(NAME floating_options
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/floating_options.sh $<TARGET_FILE:gencase> $<TARGET_FILE:solver>
                 $<TARGET_FILE:partvtk> $<TARGET_FILE:measuretool>
                 ${PROJECT_SOURCE_DIR}/cases/floating_box2d/floating_box2d_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/floating_options)
set_tests_properties(floating_options PROPERTIES LABELS "integration" TIMEOUT 300)

# A floating body and the water exchange momentum pair by pair: without gravity, in a closed
# tank, the total stays the body's start momentum to float32 rounding until the waves reach the
# walls (the script's docstring gives the bound).
add_test(NAME floating_momentum
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/floating_momentum.py $<TARGET_FILE:gencase>
                 $<TARGET_FILE:solver> ${CMAKE_CURRENT_SOURCE_DIR}/floating_momentum2d_Def.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/floating_momentum)
set_tests_properties(floating_momentum PROPERTIES LABELS "integration" TIMEOUT 300)
