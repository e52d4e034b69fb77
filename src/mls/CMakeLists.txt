particula_add_module(NAME mls DEPENDS particula::core Eigen3::Eigen)
