particula_add_tests(LABEL verification DEPENDS particula::characteristics)
