sheen_library_sources(srcs)
add_library(sheen_shadeops STATIC ${srcs})
target_include_directories(sheen_shadeops PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
sheen_unit_tests(shadeops_tests sheen_shadeops)
