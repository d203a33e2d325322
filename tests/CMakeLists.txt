find_package(Catch2 REQUIRED)
include(Catch)

# One executable per module; Catch2WithMain keeps the (slow) main out of our sources.
function(cstab_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cstab::core Catch2::Catch2WithMain)
  target_compile_options(${name} PRIVATE -Wall -Wextra -ffp-contract=off)
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

cstab_test(test_interval test_interval.cpp)
cstab_test(test_affine test_affine.cpp)
target_link_libraries(test_affine PRIVATE gmpxx gmp)  # GMP: exact sums and products
cstab_test(test_linalg_bounds test_linalg_bounds.cpp)
cstab_test(test_ahat test_ahat.cpp)
cstab_test(test_pd_loop test_pd_loop.cpp)
cstab_test(test_criteria test_criteria.cpp)
cstab_test(test_problem test_problem.cpp)

find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
cstab_test(test_model test_model.cpp)
target_link_libraries(test_model PRIVATE cstab::model ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} gmpxx gmp)  # GMP: exact sums
target_include_directories(test_model PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})

cstab_test(test_domain test_domain.cpp)
target_link_libraries(test_domain PRIVATE cstab::domain)

cstab_test(test_bounds test_bounds.cpp)
target_link_libraries(test_bounds PRIVATE cstab::bounds)

# The command-line contract: exit codes and messages of cstab-synth.
add_test(NAME cli.cstab_synth
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cstab_synth.sh $<TARGET_FILE:cstab-synth> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cstab_inspect
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cstab_inspect.sh $<TARGET_FILE:cstab-inspect> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cstab_certify
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cstab_certify.sh $<TARGET_FILE:cstab-certify>
                 $<TARGET_FILE:cstab-synth> ${PROJECT_SOURCE_DIR})
