particula_add_tests(LABEL slow DEPENDS particula::sph TIMEOUT 3600)
