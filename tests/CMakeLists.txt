# C++ tests: one executable per tests/<name>.cc, linked to ljcz_core, registered with
# ctest under the given labels.
function(ljcz_add_cxx_test name labels)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_link_libraries(${name} ljcz_core)
  deal_ii_setup_target(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

# Python tests: tests/<name>.py run on the ljcz executable and the given arguments, under
# the given labels.
function(ljcz_add_run_test name labels)
  add_test(NAME ${name}
           COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py $<TARGET_FILE:ljcz> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

ljcz_add_cxx_test(law_conformance "unit;law")
ljcz_add_cxx_test(law_constants "unit;law")
ljcz_add_cxx_test(law_peak_and_areas "unit;law")
ljcz_add_cxx_test(law_shear_in_tension "unit;law")
ljcz_add_cxx_test(law_tangent "unit;law")
ljcz_add_cxx_test(law_unloading_energy "unit;law")

# Input checks and the material-point driver, through the ljcz executable.
ljcz_add_run_test(bad_inputs "input" ${CMAKE_SOURCE_DIR})
ljcz_add_run_test(material_point "input;scene" ${CMAKE_SOURCE_DIR}/prm/material_point.prm)
ljcz_add_cxx_test(solver_patch_test "unit;solver")
ljcz_add_cxx_test(solver_cohesive_patch "unit;solver")
ljcz_add_cxx_test(solver_jacobian "unit;solver")

# Scene regressions and the parallel check, through the ljcz executable.
ljcz_add_run_test(scene_mode_I "scene" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
ljcz_add_run_test(mpi_equals_serial "mpi" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(mpi_equals_serial PROPERTIES PROCESSORS 2)
ljcz_add_run_test(checkpoint_restart "checkpoint;explicit" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
add_test(NAME checkpoint_restart_mpi
         COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_restart.py --parallel
                 $<TARGET_FILE:ljcz> ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(checkpoint_restart_mpi PROPERTIES LABELS "checkpoint;mpi;explicit" PROCESSORS 2)
ljcz_add_run_test(scene_snapback "scene;path-following"
                  ${CMAKE_SOURCE_DIR}/prm/mode_I_snapback.prm)
# Displacement control through the same snap-back with Path following/Viscous stabilisation,
# on one and two ranks.
ljcz_add_run_test(stabilised_snapback "solver;path-following;mpi"
                  ${CMAKE_SOURCE_DIR}/prm/mode_I_snapback.prm)
set_tests_properties(stabilised_snapback PROPERTIES PROCESSORS 2)
ljcz_add_run_test(stability_battery "stability" ${CMAKE_CURRENT_BINARY_DIR}/stability_battery.md)
ljcz_add_run_test(free_specimen "stability" ${CMAKE_SOURCE_DIR})
ljcz_add_run_test(held_branches "solver;friction" ${CMAKE_SOURCE_DIR})
ljcz_add_run_test(scene_peer_bar "scene;condensation"
                  ${CMAKE_SOURCE_DIR}/prm/peer_bar_bilinear.prm)
ljcz_add_run_test(scene_mode_II "scene;friction" ${CMAKE_SOURCE_DIR}/prm/mode_II.prm)
ljcz_add_run_test(scene_direct_shear "scene;friction" ${CMAKE_SOURCE_DIR}/prm/direct_shear.prm)
ljcz_add_run_test(material_sweep "scene;friction"
                  ${CMAKE_SOURCE_DIR}/prm/mode_I.prm ${CMAKE_SOURCE_DIR}/prm/mode_II.prm)
ljcz_add_run_test(scene_mesh "scene;mesh" ${CMAKE_SOURCE_DIR})
ljcz_add_run_test(scene_scb "scene;mesh" ${CMAKE_SOURCE_DIR})
ljcz_add_run_test(scene_tet_compliance "scene;mesh")
# The cylinder's serial run on one core, then on two the 2-rank run compared with it (it reads
# the serial run's outputs, kept in the build tree).
ljcz_add_run_test(scene_ucs "scene;mesh;long" ${CMAKE_SOURCE_DIR}
                  ${CMAKE_CURRENT_BINARY_DIR}/scene_ucs)
set_tests_properties(scene_ucs PROPERTIES TIMEOUT 3600 FIXTURES_SETUP ucs_serial_run)
add_test(NAME scene_ucs_mpi
         COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scene_ucs.py --parallel
                 $<TARGET_FILE:ljcz> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scene_ucs)
set_tests_properties(scene_ucs_mpi PROPERTIES LABELS "scene;mesh;mpi;long" PROCESSORS 2
                     TIMEOUT 3600 FIXTURES_REQUIRED ucs_serial_run)
# Linear solver/Factorisation reuse on the same cylinder: the path of a factorisation of
# every tangent.
ljcz_add_run_test(factorisation_reuse "solver;mesh" ${CMAKE_SOURCE_DIR}
                  ${CMAKE_CURRENT_BINARY_DIR}/factorisation_reuse)

# The command line a new user tries first.
ljcz_add_run_test(command_line "unit;output" ${CMAKE_SOURCE_DIR}/prm)

# What a run leaves to look at: the ParaView series, and the plots of every shipped prm's
# output (skipped, saying so, where no Python has matplotlib).
ljcz_add_run_test(field_series "output" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
ljcz_add_run_test(field_compression "output" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
file(GLOB LJCZ_SHIPPED_PRM CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/prm/*.prm)
# prm/ucs.prm, ucs_explicit.prm and ucs_stabilised.prm as shipped are the 8 mm cylinder,
# minutes to hours on two cores (doc/ucs.md): tests/scene_ucs.py and scene_ucs_explicit.py run
# the first two on the 20 mm mesh, tests/stabilised_snapback.py the stabilisation on a bar.
list(FILTER LJCZ_SHIPPED_PRM EXCLUDE REGEX "/ucs(_explicit|_stabilised)?\\.prm$")
foreach(prm ${LJCZ_SHIPPED_PRM})
  get_filename_component(name ${prm} NAME_WE)
  add_test(NAME plot_${name}
           COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_outputs.py $<TARGET_FILE:ljcz>
                   ${CMAKE_SOURCE_DIR}/scripts/plot.py ${prm})
  set_tests_properties(plot_${name} PROPERTIES LABELS "output;plot" SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME plot_without_matplotlib
         COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_outputs.py --without-matplotlib
                 ${CMAKE_SOURCE_DIR}/scripts/plot.py)
set_tests_properties(plot_without_matplotlib PROPERTIES LABELS "output;plot")

# The explicit solver (issue 14): Mode-I physics, the critical step, two ranks.
ljcz_add_run_test(scene_mode_I_explicit "scene;explicit" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
ljcz_add_run_test(mpi_equals_serial_explicit "mpi;explicit" ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(mpi_equals_serial_explicit PROPERTIES PROCESSORS 2)
# The UCS cylinder's full curve (issue 12) on the 20 mm mesh.
ljcz_add_run_test(scene_ucs_explicit "scene;mesh;explicit" ${CMAKE_SOURCE_DIR})

# The repository stands on its own (issue 15): every path and document section a file cites
# exists in it, and doc/parameters.md is what --print-parameters prints today.
add_test(NAME doc_references
         COMMAND ${LJCZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/doc_references.py ${CMAKE_SOURCE_DIR})
set_tests_properties(doc_references PROPERTIES LABELS "doc")
add_test(NAME parameters_doc
         COMMAND ${LJCZ_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/parameters_doc.py $<TARGET_FILE:ljcz> --check)
set_tests_properties(parameters_doc PROPERTIES LABELS "doc")

ljcz_separate_mpi_sessions()
