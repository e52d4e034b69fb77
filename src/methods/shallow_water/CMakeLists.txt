particula_add_module(NAME shallow_water DIR methods/shallow_water DEPENDS particula::core particula::mls particula::exact particula::expr particula::io particula::integrators
                     OpenMP::OpenMP_CXX)
