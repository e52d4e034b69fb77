particula_add_module(NAME conservation_law DIR methods/conservation_law DEPENDS particula::core particula::flux particula::exact particula::problems particula::io)
