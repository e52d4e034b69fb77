particula_add_tests(LABEL slow DEPENDS particula::sph_engine TIMEOUT 3600)
