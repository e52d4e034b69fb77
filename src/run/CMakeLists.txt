particula_add_module(NAME run DEPENDS particula::core particula::io particula::parallel OpenMP::OpenMP_CXX
                     particula::sph particula::characteristics
                     particula::conservation_law particula::finite_volume
                     particula::shallow_water)
target_compile_definitions(particula_run PRIVATE
  PARTICULA_VERSION="${PROJECT_VERSION}"
  PARTICULA_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
  PARTICULA_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python"
  PARTICULA_PACKAGE_DIR="${PROJECT_BINARY_DIR}/python")
