particula_add_module(NAME neighbours DEPENDS particula::core)
