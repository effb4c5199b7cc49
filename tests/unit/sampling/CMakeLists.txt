breakwater_add_test(test_sampling SOURCES test_point_sampler.cpp test_free_surface.cpp
                    test_particle_measures.cpp
                    LIBS Breakwater::sph LABELS sampling)
# The brute-force reference is compiled here: without fused multiply-adds, as the library's
# sampling sources, so that the two give the same bits.
target_compile_options(test_sampling PRIVATE -ffp-contract=off)
