# Step-style tutorial programs: tutorials/step-N/step-N.cc against the ljcz library,
# each run by ctest (label "tutorial") in its own build directory. A step's check.py,
# when present, then reads what the program wrote and compares it with theory.
function(ljcz_add_tutorial step)
  set(source_dir ${CMAKE_CURRENT_SOURCE_DIR}/${step})
  set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/${step})
  file(MAKE_DIRECTORY ${run_dir})
  add_executable(${step} ${source_dir}/${step}.cc)
  target_link_libraries(${step} ljcz_core)
  deal_ii_setup_target(${step})
  set_target_properties(${step} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${run_dir})
  add_test(NAME tutorial_${step}
           COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.py $<TARGET_FILE:${step}>
                   ${source_dir} ${run_dir})
  set_tests_properties(tutorial_${step} PROPERTIES LABELS "tutorial" TIMEOUT 120)
endfunction()

file(GLOB steps RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/step-*)
foreach(step ${steps})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${step}/${step}.cc)
    ljcz_add_tutorial(${step})
  endif()
endforeach()

ljcz_separate_mpi_sessions()
