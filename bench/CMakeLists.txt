# Measurement programs: `make bench` runs them; CI does not.

# The ULP table of docs/numerics/math.md.
add_executable(ulp_sweep ulp_sweep.cpp)
target_link_libraries(ulp_sweep PRIVATE sheen_shadeops hwy::hwy)

# The error table of docs/derivatives.md.
add_executable(derivative_accuracy derivative_accuracy.cpp)
target_link_libraries(derivative_accuracy PRIVATE sheen_shadeops)
