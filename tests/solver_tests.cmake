# Solver tests (patch test, cohesive patch, Jacobian), linked to ljcz_core.
function(ljcz_add_solver_test name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_link_libraries(${name} ljcz_core)
  deal_ii_setup_target(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "unit;solver")
endfunction()

ljcz_add_solver_test(solver_patch_test)
ljcz_add_solver_test(solver_cohesive_patch)
ljcz_add_solver_test(solver_jacobian)
