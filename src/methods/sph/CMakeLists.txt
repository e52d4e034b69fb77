particula_add_module(NAME sph DIR methods/sph DEPENDS particula::core particula::kernels particula::neighbours particula::exact particula::io OpenMP::OpenMP_CXX)
target_compile_options(particula_sph PRIVATE ${PARTICULA_NATIVE_FLAGS})
