particula_add_module(NAME finite_volume DIR methods/finite_volume DEPENDS particula::core particula::flux particula::exact particula::problems particula::io)
