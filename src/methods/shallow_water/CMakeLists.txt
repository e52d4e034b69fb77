particula_add_module(NAME shallow_water DIR methods/shallow_water DEPENDS particula::core particula::mls particula::exact particula::expr particula::io particula::integrators particula::kernels particula::neighbours
                     OpenMP::OpenMP_CXX)
