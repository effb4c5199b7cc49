# Stress suite (docs/STABILITY.md): the solver pushed off the validated cases. Each check is a
# figure with a threshold from the physics, written next to it here and in stress.py.
# Each test has a short version in the default suite (label 'integration', seconds) and a long
# one (label 'stress', minutes), which the test presets leave out (they exclude
# validation|bench|stress):
#   ctest --test-dir build/release -L stress             # the long versions only
# One solver thread each; the RESOURCE_LOCK runs them one at a time whatever ctest -j says.
set(stress_script ${CMAKE_CURRENT_SOURCE_DIR}/stress.py)
set(stress_tools --gencase $<TARGET_FILE:gencase> --solver $<TARGET_FILE:solver> --threads 1)

# stress_add(NAME LABELS TIMEOUT COMMAND ARGS...)
function(stress_add name labels timeout command)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${stress_script} ${command} ${stress_tools}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/${name}_work --out ${CMAKE_CURRENT_BINARY_DIR}/${name}
                   ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout}
                       RESOURCE_LOCK breakwater_stress ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

# 1. Still water (tests/stress/cases/still_water_Def.xml, the 2D tank at dp 0.02), 2 s and 20 s.
#    Start-up speed below g H / cs (the water-hammer speed of the initial pressure jump at the
#    walls); at rest in the second half, below 2 % of sqrt(g H) (a wave 1 dp high at dp/H = 0.04
#    moves water at 4 %: 2 % is half a spacing); probe at mid-depth within 3 % of rho0 g d (the
#    validation tolerance), its noise in time and among its particles below a quarter spacing of
#    head rho0 g dp / 4 (2 % at d = 0.25 m); mean density drift below 0.1 dp / H (0.4 %: the mean
#    density sets the volume, so this is the level moving by a tenth of a spacing).
stress_add(stress_still_water_short integration 300 still-water --tmax 2)
stress_add(stress_still_water stress 1200 still-water --tmax 20)

# 2. CFL sweep on the small dam break (tests/stress/cases/dambreak_Def.xml, dp 0.04) to 0.8 s:
#    unstable = an exclusion, DtMin reached, a non-finite value, a speed above 3 sqrt(2 g 1.2)
#    (14.6 m/s) or a failed run. The default CFL 0.2 must be at least 2x below the first unstable
#    value of Symplectic, of Verlet with VerletSteps 10 and of Verlet without density diffusion.
#    Verlet as the case has it (VerletSteps 40 with Fourtakas diffusion) is unstable from CFL 0.3
#    by its scheme (docs/STABILITY.md): the solver warns of that setting, and the check is that it
#    is stable at the default and warned (--verlet-margin 1). Short version: to 0.5 s, the 2x
#    settings at 0.2 and 0.4, the warned one at 0.2.
stress_add(stress_cfl_sweep_short integration 300 cfl-sweep --tmax 0.5 --cfl 0.2 0.4
           --verlet-cfl 0.2 --verlet-margin 1 --variant-cfl 0.2 0.4)
stress_add(stress_cfl_sweep stress 1200 cfl-sweep --tmax 0.8
           --cfl 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 --margin 2 --verlet-margin 1)

# 3. Failures must be reported, not hidden: a violent impact (tests/stress/cases/impact_Def.xml:
#    a 2 m column against a wall 0.8 m away) at its own speed of sound finishes with every
#    particle accounted for and speeds below 3 sqrt(2 g H); the same with DtMin above the CFL dt
#    counts every clamped step; the dam break with speedsound 5 m/s (coefsound cannot go below 10,
#    so it is given) reports density-range exclusions, and with PartsOutMax 0.02 stops with exit
#    code 5, exit_reason "parts out limit" and its "Stopping:" line in run.log.
stress_add(stress_failure_short integration 300 failure --tmax-impact 0.6 --tmax-lowcs 0.4)
stress_add(stress_failure stress 1200 failure --tmax-impact 1.2 --tmax-lowcs 0.8)

# 4. Lattice: the tank with fluid positions perturbed by up to 0.1 dp (seed fixed), and at dp/2
#    and 4 dp: no exclusion, no DtMin, speeds below g H / cs (0.1 dp cs / h for the perturbed
#    lattice: the largest speed a 0.1 dp displacement oscillating at cs / h can reach); the long
#    version (2 s) must also come to rest (below 2 % of sqrt(g H) in its second second).
stress_add(stress_lattice_short integration 300 lattice --tmax 0.06)
stress_add(stress_lattice stress 1800 lattice --tmax 2)

# 5. Closed box (tests/stress/cases/closed_box_Def.xml), gravity 0, a zero-mean vortex of 1 m/s:
#    fluid count and mass constant; |fluid + boundary momentum| below 1 % of the initial sum m|v|
#    (fluid-fluid forces cancel in pairs; the walls are fixed, and the centre of mass of a fluid
#    that fills a closed box cannot drift: a 1 % momentum is the whole fluid moving at 1 % of the
#    vortex speed, 0.25 dp in 0.5 s); centre of mass within 0.1 dp of where it started.
stress_add(stress_closed_box_short integration 300 closed-box --tmax 0.5)
stress_add(stress_closed_box stress 1200 closed-box --tmax 5)
