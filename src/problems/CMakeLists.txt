particula_add_module(NAME problems DEPENDS particula::core particula::expr particula::flux particula::exact particula::io)
