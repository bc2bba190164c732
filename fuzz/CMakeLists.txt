# Fuzz harnesses for the front end (frontend_fuzz.cpp) and the object-file
# reader (object_fuzz.cpp).
#
# Every build gets <harness>_fuzz_smoke: the harness with standalone_main.cpp,
# which replays the seed shaders and a fixed sequence of mutants of them, as
# the ctest tests fuzz.frontend_smoke and fuzz.object_smoke. With clang and
# SHEEN_FUZZ, the libFuzzer executables frontend_fuzz and object_fuzz are
# built too; scripts/fuzz.sh configures such a build (build-fuzz) and runs them.

set(fuzz_libs_frontend sheen_compiler)
set(fuzz_libs_object sheen_vm)

foreach(harness frontend object)
  add_executable(${harness}_fuzz_smoke ${harness}_fuzz.cpp standalone_main.cpp)
  target_link_libraries(${harness}_fuzz_smoke PRIVATE ${fuzz_libs_${harness}})
endforeach()

if(SHEEN_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Without instrumented libraries the fuzzer sees coverage of the harness
  # alone and learns nothing about the compiler.
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(WARNING "SHEEN_FUZZ: CMAKE_CXX_FLAGS lacks -fsanitize=fuzzer-no-link, so the libraries are not "
                    "instrumented for coverage; configure with scripts/fuzz.sh")
  endif()
  foreach(harness frontend object)
    add_executable(${harness}_fuzz ${harness}_fuzz.cpp)
    target_compile_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${harness}_fuzz PRIVATE ${fuzz_libs_${harness}})
  endforeach()
endif()

# The smoke tests replay the seeds and the shaders of the project, then try
# mutants of them for at most 15 s each (a few seconds on an idle machine),
# well under the 60 s timeout on a loaded two-core machine. Object seeds are
# *.object files, since *.slo is git-ignored; the object reader also gets the
# objects of the standard shaders this build compiles.
set(smoke_seeds
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus-seed
    ${CMAKE_SOURCE_DIR}/testsuite
    ${SHEEN_SHARED_DIR}/seed-shaders
    ${CMAKE_SOURCE_DIR}/stdlib)
set(smoke_options --seconds 15 --timeout 10 --ext .sl --ext .object --ext .slo)
add_dependencies(object_fuzz_smoke stdlib_shaders)
# The reader is some fifty times faster than the compiler: give it more mutants.
add_test(NAME fuzz.frontend_smoke COMMAND frontend_fuzz_smoke ${smoke_options} --iterations 5000 ${smoke_seeds})
add_test(NAME fuzz.object_smoke COMMAND object_fuzz_smoke ${smoke_options} --iterations 100000 ${smoke_seeds}
                                        ${CMAKE_BINARY_DIR}/shaders)
set_tests_properties(fuzz.frontend_smoke fuzz.object_smoke PROPERTIES TIMEOUT 60)
