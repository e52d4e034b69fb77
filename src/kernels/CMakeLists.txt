particula_add_module(NAME kernels DEPENDS particula::core)
