# Unit tests run under mpirun with 1 and 2 ranks; integration tests drive the
# salto executable through tests/integration/*.sh.
find_program(MPIEXEC_BIN NAMES mpirun mpiexec REQUIRED)
set(MPI_FLAGS --oversubscribe --allow-run-as-root)

add_executable(salto_tests
  test_main.cpp test_case_file.cpp test_poisson.cpp test_laminar.cpp test_orders.cpp
  test_channel.cpp test_particle_forces.cpp test_collisions.cpp test_interpolation.cpp
  test_two_way.cpp test_grain_flight.cpp test_state_interpolation.cpp
  test_openfoam_channel.cpp test_orr_sommerfeld.cpp test_xz_scheme.cpp test_hdf5_file.cpp
  test_grain_checkpoint.cpp)
target_link_libraries(salto_tests PRIVATE salto_lib GTest::gtest)
target_compile_options(salto_tests PRIVATE ${SALTO_WARNINGS})

add_executable(compare_checkpoints compare_checkpoints.cpp)
target_link_libraries(compare_checkpoints PRIVATE salto_lib)
add_executable(hold_file_semaphore hold_file_semaphore.cpp)
target_link_libraries(hold_file_semaphore PRIVATE pthread)

# Labels: `ctest -L unit` (seconds: single models, by hand or exact values),
# `-L verification` (convergence orders, solver agreement, conservation),
# `-L integration` (the salto executable on whole scenes).
set(VERIFICATION_SUITES
  "Poisson*:*Poiseuille*:Orders*:Channel*:*Projection*:Interpolation*:TwoWay*:XzScheme*:Schemes/*")
foreach(np 1 2)
  add_test(NAME unit_np${np}
           COMMAND ${MPIEXEC_BIN} ${MPI_FLAGS} -np ${np} $<TARGET_FILE:salto_tests>
                   --gtest_filter=-${VERIFICATION_SUITES})
  set_tests_properties(unit_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 600 LABELS unit)
  add_test(NAME verification_np${np}
           COMMAND ${MPIEXEC_BIN} ${MPI_FLAGS} -np ${np} $<TARGET_FILE:salto_tests>
                   --gtest_filter=${VERIFICATION_SUITES})
  set_tests_properties(verification_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 600
                       LABELS verification)
endforeach()

file(GLOB INTEGRATION_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/test_*.sh)
foreach(script ${INTEGRATION_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script} $<TARGET_FILE:salto>
           $<TARGET_FILE:compare_checkpoints> ${CMAKE_SOURCE_DIR}
           $<TARGET_FILE:hold_file_semaphore>)
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS integration)
endforeach()

# Hard cases (`ctest -L stability`): stiff, dense, long and fast scenes that
# must stay bounded and clean (tests/stability/README.md), at reduced length.
file(GLOB STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_*.cpp)
add_executable(salto_stability_tests test_main.cpp ${STABILITY_SOURCES})
target_link_libraries(salto_stability_tests PRIVATE salto_lib GTest::gtest)
target_compile_options(salto_stability_tests PRIVATE ${SALTO_WARNINGS})
add_test(NAME stability_models COMMAND ${MPIEXEC_BIN} ${MPI_FLAGS} -np 1
                                       $<TARGET_FILE:salto_stability_tests>)
set_tests_properties(stability_models PROPERTIES TIMEOUT 300 LABELS stability)
file(GLOB STABILITY_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_*.sh)
foreach(script ${STABILITY_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME stability_${name} COMMAND bash ${script} $<TARGET_FILE:salto>
           $<TARGET_FILE:compare_checkpoints> ${CMAKE_SOURCE_DIR}
           $<TARGET_FILE:hold_file_semaphore>)
  set_tests_properties(stability_${name} PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS stability)
endforeach()

# Fuzz targets (tests/fuzz): with SALTO_FUZZ, libFuzzer programs (`make fuzz`);
# in every build, a driver that replays their seed corpora, as tests.
foreach(target case_file hdf5_inputs)
  if(SALTO_FUZZ)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp fuzz/corpus_main.cpp)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE salto_lib)
  target_compile_options(fuzz_${target} PRIVATE ${SALTO_WARNINGS})
endforeach()
if(NOT SALTO_FUZZ)
  add_test(NAME fuzz_corpus_case_file
           COMMAND fuzz_case_file ${CMAKE_SOURCE_DIR}/cases ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/case_file)
  add_test(NAME fuzz_corpus_hdf5_inputs
           COMMAND ${MPIEXEC_BIN} ${MPI_FLAGS} -np 1 $<TARGET_FILE:fuzz_hdf5_inputs>
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/hdf5_inputs)
  set_tests_properties(fuzz_corpus_case_file fuzz_corpus_hdf5_inputs PROPERTIES TIMEOUT 120 LABELS unit)
endif()
