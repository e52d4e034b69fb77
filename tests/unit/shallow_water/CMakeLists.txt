particula_add_tests(LABEL unit DEPENDS particula::shallow_water)
