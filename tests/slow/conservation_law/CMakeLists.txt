particula_add_tests(LABEL slow DEPENDS particula::conservation_law)
