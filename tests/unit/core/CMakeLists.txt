particula_add_tests(LABEL unit DEPENDS particula::core)
