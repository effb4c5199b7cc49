# Google Benchmark micro-benchmarks; whole-case benchmarks are the scripts beside this file.
add_executable(bench_gencase bench_gencase.cpp)
target_link_libraries(bench_gencase PRIVATE gencase_core benchmark::benchmark breakwater_options)
add_executable(bench_neighbour bench_neighbour.cpp)
target_link_libraries(bench_neighbour PRIVATE Breakwater::sph benchmark::benchmark breakwater_options)
# Partition quality at any number of (oversubscribed) ranks: bench/partition_scale.sh.
add_executable(partition_quality partition_quality.cpp)
target_link_libraries(partition_quality PRIVATE solver_core breakwater_options)
# One interaction pass over run directories, sizes interleaved in one process:
# bench_interaction RUNDIR [RUNDIR ...] (bench/interaction_scale.sh runs a ladder).
add_executable(bench_interaction bench_interaction.cpp)
target_link_libraries(bench_interaction PRIVATE solver_core benchmark::benchmark breakwater_options)
