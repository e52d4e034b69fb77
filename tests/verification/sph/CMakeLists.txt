particula_add_tests(LABEL verification DEPENDS particula::sph_engine)
