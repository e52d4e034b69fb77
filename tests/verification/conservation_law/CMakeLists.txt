particula_add_tests(LABEL verification DEPENDS particula::conservation_law particula::finite_volume)
