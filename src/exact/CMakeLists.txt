particula_add_module(NAME exact DEPENDS particula::core particula::expr particula::flux)
