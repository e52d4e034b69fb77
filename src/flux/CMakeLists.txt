particula_add_module(NAME flux DEPENDS particula::core particula::expr)
