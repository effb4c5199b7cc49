# Validation against experiments and theory (docs/VALIDATION.md). Each test runs whole
# simulations for minutes, so they carry the label 'validation', which the test presets exclude:
#   ctest --test-dir build/release -L validation
# The RESOURCE_LOCK runs them one at a time whatever ctest -j says: each uses both cores.
# Thresholds come from the experiment and the physics (docs/VALIDATION.md), not from the
# measured values.
set(validation_python /usr/bin/python3)
set(validation_tools --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver> --threads 2)

# 2D dam break against Martin & Moyce (1952). Both tests share one work dir: the dp 0.01 test
# reuses the dp 0.02 run when it is current and plots both resolutions.
# RMS < 15 %: codes in the DualSPHysics formulation run 10-17 % ahead of this experiment
# (gate removal, wall friction); the dp 0.01 RMS may exceed dp 0.02's by at most 2 %, the
# largest scatter of the 15 points about a smooth curve (1.3 %) rounded up.
add_test(NAME validation_dambreak2d_dp02
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/dambreak2d.py
                 --dp 0.02 --rms-max 0.15 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/dambreak2d_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dambreak2d_dp02)
add_test(NAME validation_dambreak2d_dp01
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/dambreak2d.py
                 --dp 0.02 0.01 --rms-max 0.15 --max-rms-increase 0.02 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/dambreak2d_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dambreak2d_dp01)
set_tests_properties(validation_dambreak2d_dp02 PROPERTIES TIMEOUT 1800)
set_tests_properties(validation_dambreak2d_dp01 PROPERTIES TIMEOUT 5400
                     DEPENDS validation_dambreak2d_dp02)

# Still water: at rest at the end (max speed < 2 % sqrt(g H)), no start-up speed above the
# water-hammer speed g H / cs, no particle lost, pressure within 3 % of rho0 g d.
foreach(dim 2d 3d)
  add_test(NAME validation_still_water_${dim}
           COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/still_water.py
                   --case ${PROJECT_SOURCE_DIR}/cases/still_water_${dim}/still_water_${dim}_Def.xml
                   --speed-frac 0.02 --pressure-tol 0.03 ${validation_tools}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/still_water_work
                   --out ${CMAKE_CURRENT_BINARY_DIR}/still_water_${dim})
  set_tests_properties(validation_still_water_${dim} PROPERTIES TIMEOUT 1800)
endforeach()

# OMP_WAIT_POLICY=PASSIVE: on a shared machine (more runnable threads than cores) threads that
# spin at the end of each parallel loop steal the core from the one still working; passive
# waiting made the 2D dam break 3 to 7 times faster under load (docs/VALIDATION.md). Results do
# not depend on it.
set_tests_properties(validation_dambreak2d_dp02 validation_dambreak2d_dp01
                     validation_still_water_2d validation_still_water_3d
                     PROPERTIES LABELS validation RESOURCE_LOCK breakwater_cores
                                ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Stokes's first problem on a sliding bed: mDBC's slip modes against the exact profile at dp
# 0.005 and 0.0025 m (10 and 20 particles across the layer). No-slip (SlipMode 2): the RMS
# error at t = 1.5 s (0.6 H^2 / nu, the profile smooth over the depth) at most (h/H)^2 of the
# bed's speed, the size of the SPH viscous term's and the mirrored velocity's second-order
# errors, and smaller at the finer dp; free slip (3):
# no shear, the water stays at rest (speeds below 1e-3 of the bed's, rounding and pressure
# noise); SlipMode 1 is reported.
add_test(NAME validation_stokes_layer
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/stokes_layer.py
                 --dp 0.005 0.0025 --modes 2 1 3 --c-h2 1 --free-slip-frac 1e-3 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/stokes_layer_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/stokes_layer)
set_tests_properties(validation_stokes_layer PROPERTIES TIMEOUT 1800
                     LABELS validation RESOURCE_LOCK breakwater_cores
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# SPHERIC Test 2 (3D dam break on a box, Kleefsman et al. 2005) at dp 0.02, t = 0 to 1.5 s
# (docs/VALIDATION.md, "SPHERIC Test 2"). Thresholds catch a wrong flow, not resolution effects: arrival
# of the front at H3, H2, H1 and the time of the filtered P1 peak within 0.1 s (0.3-0.5 m of
# front travel at 3-5 m/s); RMS of each water height and the H4 minimum within 0.05 m (2.5 dp,
# 9 % of the column); filtered P1 peak within a factor 2 of the experiment's; at most 1 % of
# the fluid particles lost (5.5 mm of the 0.55 m column, a quarter dp).
add_test(NAME validation_spheric_test2
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/spheric_test2.py
                 --dp 0.02 --arrival-tol 0.1 --h-rms-max 0.05 --h4min-tol 0.05
                 --p-peak-ratio 0.5 2.0 --p-peak-time-tol 0.1 --max-lost 0.01
                 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/spheric_test2_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/spheric_test2)
set_tests_properties(validation_spheric_test2 PROPERTIES TIMEOUT 5400
                     LABELS validation RESOURCE_LOCK breakwater_cores
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Irregular waves (JONSWAP, Hs 0.06 m, Tp 1.2 s) in the wave flume at its dp 0.02, 60 s: Hm0 at
# x = 1, 2, 3 m over t = 10-58 s within 10 % of Hs (the issue's figure; over that window the
# generator's own series at each gauge has Hm0 = Hs to 1e-6, so the whole error is the flume's).
# docs/WAVES.md records the figures: with mDBC (the case's Boundary 2) -2.7 / -5.5 / -8.2 %
# (2026-12-16); under DBC the height lost before x = 1 m made it fail.
add_test(NAME validation_irregular_waves
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/irregular_waves.py
                 --hm0-tol 0.10 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/irregular_waves_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/irregular_waves)
set_tests_properties(validation_irregular_waves PROPERTIES TIMEOUT 3600
                     LABELS validation RESOURCE_LOCK breakwater_cores
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Floating bodies at rest (docs/VALIDATION.md, "Floating bodies"): a box of relative density
# 0.5 in 2D and 3D and a sphere of 0.5 in 3D settle to their Archimedes draft; the mean draft
# over the last second within dp / 2 of it, the resolution of the SPH free surface.
set(floating_cases
  "box2d box ${PROJECT_SOURCE_DIR}/cases/floating_box2d/floating_box2d_Def.xml"
  "box3d box ${CMAKE_CURRENT_SOURCE_DIR}/cases/floating_box3d_Def.xml"
  "sphere3d sphere ${CMAKE_CURRENT_SOURCE_DIR}/cases/floating_sphere3d_Def.xml")
foreach(entry ${floating_cases})
  separate_arguments(fields UNIX_COMMAND "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 shape)
  list(GET fields 2 def)
  add_test(NAME validation_floating_buoyancy_${name}
           COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/floating_buoyancy.py
                   --case ${def} --shape ${shape} --window 1 --tol-dp 0.5 ${validation_tools}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/floating_work
                   --out ${CMAKE_CURRENT_BINARY_DIR}/floating_buoyancy)
  set_tests_properties(validation_floating_buoyancy_${name} PROPERTIES TIMEOUT 3600
                       LABELS validation RESOURCE_LOCK breakwater_cores
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()

# A floating box in flap-made waves, Hadzic et al. (2005) (docs/VALIDATION.md, "Floating box in
# waves"): wave probes, heave, roll and sway at three resolutions (8, 10 and 12 particles across
# the box; about 5, 12 and 20 minutes here) against the experiment. Limits from the physics, set
# before the runs: a probe's RMS error under 20 % of its measured crest-to-trough range (the
# waves' height and phase after 1-3 m of travel), each body motion's under 25 % (the body's
# response adds the box's own resolution, 4-6 particles high).
add_test(NAME validation_floating_waves
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/floating_waves.py
                 --dp 0.0125 0.01 0.008333333333333333 --wave-rms-frac 0.2 --body-rms-frac 0.25
                 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/floating_waves_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/floating_waves)
set_tests_properties(validation_floating_waves PROPERTIES TIMEOUT 7200
                     LABELS validation RESOURCE_LOCK breakwater_cores
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Free heave decay (docs/VALIDATION.md, "Free heave decay"): the damped period of a box released
# above its draft, at dp 0.02, 0.01 and 0.00667 (5, 10 and 15 particles high), against linear
# theory with the finest run's added mass: within 5 % (the period's change from a dp to the
# next is the resolution's error; 5 % is the added mass moving by about 10 % of M + A33).
add_test(NAME validation_floating_heave
         COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/floating_heave.py
                 --dp 0.02 0.01 0.006666666666666667 --period-tol 0.05 ${validation_tools}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/floating_heave_work
                 --out ${CMAKE_CURRENT_BINARY_DIR}/floating_heave)
set_tests_properties(validation_floating_heave PROPERTIES TIMEOUT 3600
                     LABELS validation RESOURCE_LOCK breakwater_cores
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Hydrostatic loads (docs/VALIDATION.md, "Loads on walls"): the side walls of a still tank hold
# rho g H^2 W / 2 (within 0.5 %) at a third of the depth (within dp / 4), and all the walls
# together the water's weight (within 0.1 %), in 2D at dp 0.02 and 0.01 and in 3D at dp 0.02,
# with DBC and mDBC; the force gauges on each wall measure them, and measuretool's wall sensors
# the pressure on the left wall (mDBC, 2D).
foreach(dim 2d 3d)
  if(dim STREQUAL 2d)
    set(dps 0.02 0.01)
  else()
    set(dps 0.02)
  endif()
  add_test(NAME validation_hydrostatic_force_${dim}
           COMMAND ${validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic_force.py
                   --case ${CMAKE_CURRENT_SOURCE_DIR}/cases/hydrostatic_tank${dim}_Def.xml --dp ${dps}
                   --boundary 1 2 ${validation_tools} --measuretool $<TARGET_FILE:measuretool>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/hydrostatic_work
                   --out ${CMAKE_CURRENT_BINARY_DIR}/hydrostatic)
  set_tests_properties(validation_hydrostatic_force_${dim} PROPERTIES TIMEOUT 3600
                       LABELS validation RESOURCE_LOCK breakwater_cores
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()
