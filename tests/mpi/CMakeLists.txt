# Distributed runs (label mpi): each case on 1, 2, 3 and 4 ranks through mpirun, the final
# particles bit-identical to the 1-rank run's.  Small counts and short end times.
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
function(particula_mpi_test name)
  add_test(NAME mpi.${name} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_bit_identical.sh"
           $<TARGET_FILE:particula> ${ARGN})
  set_tests_properties(mpi.${name} PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 120)
endfunction()
set(short --set output.initial=true --set output.csv=false)
particula_mpi_test(sod sod ${short} --set particles.count=100 --set time.end=0.01 --set "output.times=[0.01]")
particula_mpi_test(sedov_2d sedov_2d --momentum ${short} --set particles.count=24 --set time.end=0.004 --set "output.times=[0.004]")
particula_mpi_test(gresho_2d gresho_2d --momentum ${short} --set particles.count=24 --set time.end=0.02 --set "output.times=[0.02]")
particula_mpi_test(kelvin_helmholtz_2d kelvin_helmholtz_2d --momentum ${short} --set particles.count=24 --set time.end=0.02 --set "output.times=[0.02]")
# A skin of a fiftieth of the support: a rebuild (migration, a new halo and Verlet lists) every
# step or two, between steps that walk the lists over the halo kept in place.
particula_mpi_test(kelvin_helmholtz_2d_rebuilds kelvin_helmholtz_2d --momentum ${short} --set sph.verlet_skin=0.02 --set particles.count=24 --set time.end=0.02 --set "output.times=[0.02]")
particula_mpi_test(sedov_3d sedov_3d --momentum ${short} --set sph.time_steps=global --set particles.count=10 --set time.end=0.003 --set "output.times=[0.003]")
add_test(NAME mpi.rank_killed COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_rank_killed.sh" $<TARGET_FILE:particula>)
set_tests_properties(mpi.rank_killed PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 120)
add_test(NAME mpi.halo_kept COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_halo_kept.sh" $<TARGET_FILE:particula>)
set_tests_properties(mpi.halo_kept PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 120)
# Checkpoints and resume across ranks: SIGTERM mid-run and mpirun ... resume on 1, 2 and 3 ranks,
# equal to the uninterrupted run bit for bit; other rank counts refused.  With walls (every
# step a rebuild) and periodic (the Verlet lists and the halo kept between rebuilds).
function(particula_mpi_resume_test name)
  add_test(NAME mpi.resume_${name} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_resume.sh"
           $<TARGET_FILE:particula> ${ARGN})
  set_tests_properties(mpi.resume_${name} PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 180)
endfunction()
particula_mpi_resume_test(sod sod --set particles.count=200 --set time.end=0.1 --set "output.times=[0.05]" --set output.csv=false)
particula_mpi_resume_test(kelvin_helmholtz_2d kelvin_helmholtz_2d --set particles.count=24 --set time.end=0.1 --set "output.times=[0.05]" --set output.csv=false)
add_test(NAME mpi.physical_check COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_physical_check.sh" $<TARGET_FILE:particula>)
set_tests_properties(mpi.physical_check PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 120)
# An error of rank 0 alone (its disk full) ends every rank with the serial program's status.
add_test(NAME mpi.disk_full COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_disk_full.sh" $<TARGET_FILE:particula>)
set_tests_properties(mpi.disk_full PROPERTIES LABELS mpi ENVIRONMENT "${mpi_env}" TIMEOUT 120)
