particula_add_module(NAME sph DIR methods/sph DEPENDS particula::core particula::kernels particula::neighbours particula::exact particula::io particula::parallel
                     hdf5::hdf5 OpenMP::OpenMP_CXX)
# The engine (engine/*.hpp) is private to the method: the library's sources include it, and the
# tests and benchmarks that drive it directly link particula::sph_engine.
target_include_directories(particula_sph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(particula_sph_engine INTERFACE)
add_library(particula::sph_engine ALIAS particula_sph_engine)
target_include_directories(particula_sph_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(particula_sph_engine INTERFACE particula_sph)
# Each solver file takes most of a minute on its own: compiled side by side, not in one unity file.
set_source_files_properties(simulation_1d.cpp simulation_2d.cpp simulation_3d.cpp solver_cubic.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The distributed solver (MPI, docs/parallel.md): one file per dimension, as the serial ones.
if(PARTICULA_MPI)
  set(distributed_sources distributed/simulation_1d.cpp distributed/simulation_2d.cpp
      distributed/simulation_3d.cpp)
  target_sources(particula_sph PRIVATE ${distributed_sources})
  set_source_files_properties(${distributed_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
