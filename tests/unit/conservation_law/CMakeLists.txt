particula_add_tests(LABEL unit DEPENDS particula::conservation_law)
