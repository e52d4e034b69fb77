particula_add_module(NAME characteristics DIR methods/characteristics DEPENDS particula::core particula::expr particula::integrators particula::exact particula::io)
