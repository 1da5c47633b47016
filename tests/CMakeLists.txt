# The tests mirror src/: one GoogleTest program per module (tests/core,
# tests/flow, tests/particles, tests/coupling, tests/app), each run under
# mpirun on 1 and 2 ranks and labelled by its folder (`ctest -L flow`);
# integration scripts drive the salto executable (tests/integration), the
# hard cases are tests/stability, the fuzz targets tests/fuzz. What the tests
# share, and the oracles they check against, are in tests/support.
find_program(MPIEXEC_BIN NAMES mpirun mpiexec REQUIRED)
set(MPI_FLAGS --oversubscribe --allow-run-as-root)

add_library(salto_test_support STATIC support/test_main.cpp support/orr_sommerfeld.cpp)
target_include_directories(salto_test_support PUBLIC support)
target_link_libraries(salto_test_support PUBLIC salto_lib GTest::gtest)
target_compile_options(salto_test_support PRIVATE ${SALTO_WARNINGS})

set(SALTO_TEST_MODULES core flow particles coupling app)
foreach(module ${SALTO_TEST_MODULES})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  add_executable(salto_${module}_tests ${sources})
  target_link_libraries(salto_${module}_tests PRIVATE salto_test_support)
  target_compile_options(salto_${module}_tests PRIVATE ${SALTO_WARNINGS})
  foreach(np 1 2)
    add_test(NAME ${module}_np${np}
             COMMAND ${MPIEXEC_BIN} ${MPI_FLAGS} -np ${np} $<TARGET_FILE:salto_${module}_tests>)
    set_tests_properties(${module}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 600 LABELS ${module})
  endforeach()
endforeach()
target_link_libraries(salto_app_tests PRIVATE salto_app)

add_executable(compare_checkpoints support/compare_checkpoints.cpp)
target_link_libraries(compare_checkpoints PRIVATE salto_lib)
add_executable(hold_file_semaphore support/hold_file_semaphore.cpp)
target_link_libraries(hold_file_semaphore PRIVATE pthread)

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
add_executable(salto_stability_tests ${STABILITY_SOURCES})
target_link_libraries(salto_stability_tests PRIVATE salto_test_support)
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
  set_tests_properties(fuzz_corpus_case_file fuzz_corpus_hdf5_inputs PROPERTIES TIMEOUT 120 LABELS fuzz)
endif()
