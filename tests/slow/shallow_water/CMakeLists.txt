particula_add_tests(LABEL slow DEPENDS particula::shallow_water)
