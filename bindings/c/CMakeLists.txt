# The C API (include/sheen/sheen.h, docs/c-api.md): libsheen, a shared
# library over the compiler and the runtime that exports the sheen_* calls
# and nothing else (sheen.map); its test, a C99 program; the C++ API over
# it (include/sheen/sheen.hpp, docs/cpp-api.md), a header; and the C and
# C++ host examples (examples/c_host, examples/cpp_host), built here against
# the build tree and, by the install test, out of tree against an installed prefix.
add_library(sheen SHARED sheen_c.cpp callback_rays.cpp callback_textures.cpp)
add_library(Sheen::sheen ALIAS sheen)
target_include_directories(sheen PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
find_package(glm REQUIRED)
target_link_libraries(sheen PRIVATE sheen_compiler sheen_vm nlohmann_json::nlohmann_json glm::glm)
target_link_options(sheen PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/sheen.map)
set_target_properties(sheen PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sheen.map)
set_target_properties(sheen PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                                       BUILD_RPATH ${CMAKE_BINARY_DIR}/lib INSTALL_RPATH "$ORIGIN")
# An installed libsheen is versioned (libsheen.so.MAJOR, and the symlinks a
# linker and a loader look for). The Python wheel's copy is private to the
# module beside it, and a wheel cannot hold symlinks (each would become a
# third copy of the library): unversioned there, it is one file.
if(NOT SKBUILD)
  set_target_properties(sheen PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

add_executable(c_api_test c_api_test.c)
set_target_properties(c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(c_api_test PRIVATE -pedantic)
target_link_libraries(c_api_test PRIVATE sheen m)
# Its second argument is a folder of test plugins, for sheen_set_plugin_path.
add_test(NAME c_api COMMAND c_api_test ${CMAKE_SOURCE_DIR}/stdlib $<TARGET_FILE_DIR:testops_plugin>
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(c_api_test testops_plugin)
set_tests_properties(c_api PROPERTIES PASS_REGULAR_EXPRESSION " passed, 0 failed")

add_executable(c_host ${CMAKE_SOURCE_DIR}/examples/c_host/c_host.c)
set_target_properties(c_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(c_host PRIVATE -pedantic)
target_link_libraries(c_host PRIVATE sheen m)
add_test(NAME examples.c_host COMMAND c_host ${CMAKE_SOURCE_DIR}/stdlib c_host.png WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(examples.c_host PROPERTIES PASS_REGULAR_EXPRESSION "formula [0-9.e+-]*: ok")

# The C++ API's test: the public header and libsheen only, as C++17.
add_executable(cpp_api_test cpp_api_test.cpp)
set_target_properties(cpp_api_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(cpp_api_test PRIVATE sheen GTest::gtest_main)
target_compile_definitions(cpp_api_test PRIVATE SHEEN_STDLIB_DIR="${CMAKE_SOURCE_DIR}/stdlib"
                                               SHEEN_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:testops_plugin>")
add_dependencies(cpp_api_test testops_plugin)
gtest_discover_tests(cpp_api_test DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# C++17 and no more, as a host's build may be.
add_executable(cpp_host ${CMAKE_SOURCE_DIR}/examples/cpp_host/cpp_host.cpp)
set_target_properties(cpp_host PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(cpp_host PRIVATE -pedantic)
target_link_libraries(cpp_host PRIVATE sheen)
add_test(NAME examples.cpp_host COMMAND cpp_host WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(examples.cpp_host PROPERTIES PASS_REGULAR_EXPRESSION "see its colour: ok")

# Installed: the library, its headers and a CMake package (find_package(Sheen), Sheen::sheen).
include(CMakePackageConfigHelpers)
install(TARGETS sheen EXPORT SheenTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_SOURCE_DIR}/include/sheen/sheen.h ${CMAKE_SOURCE_DIR}/include/sheen/sheen.hpp
              ${CMAKE_SOURCE_DIR}/include/sheen/shadeop.h ${CMAKE_SOURCE_DIR}/include/sheen/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sheen)
install(EXPORT SheenTargets NAMESPACE Sheen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sheen)
configure_package_config_file(SheenConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/SheenConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sheen)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SheenConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SheenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/SheenConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sheen)

# The installed tree, and the hosts built out of tree against it (examples/c_host, examples/cpp_host).
add_test(NAME install.out_of_tree_host
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
