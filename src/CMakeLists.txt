# Modules, lowest level first.  A module depends only on the ones above it; a method never
# depends on another method.  Each module directory holds a one-line CMakeLists.txt calling
# particula_add_module().
particula_add_module(NAME core DEPENDS fmt::fmt)
particula_add_module(NAME expr DEPENDS particula::core)

foreach(m parallel integrators flux exact kernels neighbours mls io)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt")
    add_subdirectory(${m})
  endif()
endforeach()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/problems/CMakeLists.txt")
  add_subdirectory(problems)
endif()

foreach(m characteristics conservation_law finite_volume shallow_water sph)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/methods/${m}/CMakeLists.txt")
    add_subdirectory(methods/${m})
  endif()
endforeach()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/run/CMakeLists.txt")
  add_subdirectory(run)
endif()
