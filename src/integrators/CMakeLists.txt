particula_add_module(NAME integrators DEPENDS particula::core)
