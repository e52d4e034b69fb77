particula_add_tests(LABEL unit DEPENDS particula::finite_volume)
