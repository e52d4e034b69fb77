particula_add_module(NAME shallow_water DIR methods/shallow_water DEPENDS particula::core particula::mls particula::exact particula::expr particula::io particula::integrators particula::kernels particula::neighbours
                     OpenMP::OpenMP_CXX)
# sqrt without errno: the conservative scheme's reconstruction and Riemann loops vectorise
# (the values are the same, IEEE square roots either way).
target_compile_options(particula_shallow_water PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
