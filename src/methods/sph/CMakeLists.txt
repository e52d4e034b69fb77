particula_add_module(NAME sph DIR methods/sph DEPENDS particula::core particula::kernels particula::neighbours particula::exact particula::io OpenMP::OpenMP_CXX)
