# cstab_core: numerics, LTI norms, criteria, synthesis, problem files.
# Third-party types other than Eigen stay out of the public headers; yaml-cpp is PRIVATE.
add_library(cstab_core
  src/interval.cpp
  src/linalg_bounds.cpp
  src/statespace.cpp
  src/ahat.cpp
  src/pd_loop.cpp
  src/criteria.cpp
  src/synthesis.cpp
  src/problem.cpp
  src/report.cpp
)
add_library(cstab::core ALIAS cstab_core)
target_include_directories(cstab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cstab_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
# The interval arithmetic relies on IEEE 754 round-to-nearest results of single operations:
# no contraction into FMA, no fast-math.
target_compile_options(cstab_core PRIVATE -Wall -Wextra -ffp-contract=off)
