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

# cstab_model: URDF chains and the generic kinematics/dynamics (urdfdom, TinyXML PRIVATE).
find_package(urdfdom REQUIRED)
find_library(CSTAB_TINYXML_LIB tinyxml REQUIRED)
add_library(cstab_model src/urdf.cpp src/model_problem.cpp src/uncertainty.cpp src/affine_tip.cpp)
add_library(cstab::model ALIAS cstab_model)
target_include_directories(cstab_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(cstab_model PUBLIC cstab_core PRIVATE ${urdfdom_LIBRARIES} ${CSTAB_TINYXML_LIB})
target_compile_options(cstab_model PRIVATE -Wall -Wextra -ffp-contract=off)

# cstab_domain: the workspace as a CGAL polygon. The only target that sees CGAL (which adds
# -frounding-math to every file of the target that links it).
find_package(CGAL REQUIRED)
add_library(cstab_domain src/workspace.cpp)
add_library(cstab::domain ALIAS cstab_domain)
target_link_libraries(cstab_domain PUBLIC cstab_model PRIVATE CGAL::CGAL)
target_compile_options(cstab_domain PRIVATE -Wall -Wextra -ffp-contract=off)

# cstab_bounds: certified worst-case bounds by branch-and-bound over the workspace.
add_library(cstab_bounds src/certify.cpp src/certify_report.cpp src/search.cpp src/refine.cpp)
add_library(cstab::bounds ALIAS cstab_bounds)
target_link_libraries(cstab_bounds PUBLIC cstab_domain Threads::Threads PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt PkgConfig::IPOPT)
target_compile_options(cstab_bounds PRIVATE -Wall -Wextra -ffp-contract=off)
