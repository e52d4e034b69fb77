particula_add_tests(LABEL verification DEPENDS particula::shallow_water)
