particula_add_module(NAME mls DEPENDS particula::core Eigen3::Eigen)
# GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code (the intrinsics'
# deliberately undefined registers) when the build targets the host CPU: a false positive in
# code that is not ours, silenced for the targets that compile Eigen.
target_compile_options(particula_mls PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
