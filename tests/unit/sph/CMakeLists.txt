particula_add_tests(LABEL unit DEPENDS particula::sph_engine)
