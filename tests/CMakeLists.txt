# C++ tests: one executable per tests/<name>.cc, linked to ljcz_core, registered with
# ctest under the given labels.
function(ljcz_add_cxx_test name labels)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_link_libraries(${name} ljcz_core)
  deal_ii_setup_target(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

ljcz_add_cxx_test(law_constants "unit;law")
ljcz_add_cxx_test(law_peak_and_areas "unit;law")
ljcz_add_cxx_test(law_tangent "unit;law")
ljcz_add_cxx_test(law_unloading_energy "unit;law")
ljcz_add_cxx_test(law_no_nan "unit;law")
ljcz_add_cxx_test(law_registry "unit;law")

# Input checks and the material-point driver, through the ljcz executable.
add_test(NAME bad_inputs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py $<TARGET_FILE:ljcz>)
set_tests_properties(bad_inputs PROPERTIES LABELS "input")
add_test(NAME material_point
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/material_point.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/material_point.prm)
set_tests_properties(material_point PROPERTIES LABELS "input;scene")
ljcz_add_cxx_test(solver_patch_test "unit;solver")
ljcz_add_cxx_test(solver_cohesive_patch "unit;solver")
ljcz_add_cxx_test(solver_jacobian "unit;solver")

# Scene regressions and the parallel check, through the ljcz executable.
add_test(NAME scene_mode_I
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_mode_I.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(scene_mode_I PROPERTIES LABELS "scene")
add_test(NAME mpi_equals_serial
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equals_serial.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(mpi_equals_serial PROPERTIES LABELS "mpi" PROCESSORS 2)
add_test(NAME scene_snapback
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_snapback.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I_snapback.prm)
set_tests_properties(scene_snapback PROPERTIES LABELS "scene;path-following")
add_test(NAME stability_battery
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability_battery.py $<TARGET_FILE:ljcz>
                 ${CMAKE_CURRENT_BINARY_DIR}/stability_battery.md)
set_tests_properties(stability_battery PROPERTIES LABELS "stability")
add_test(NAME scene_peer_bar
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_peer_bar.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/peer_bar_bilinear.prm)
set_tests_properties(scene_peer_bar PROPERTIES LABELS "scene;condensation")
add_test(NAME scene_mode_II
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_mode_II.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_II.prm)
set_tests_properties(scene_mode_II PROPERTIES LABELS "scene;friction")
add_test(NAME scene_direct_shear
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_direct_shear.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/direct_shear.prm)
set_tests_properties(scene_direct_shear PROPERTIES LABELS "scene;friction")
add_test(NAME material_sweep
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/material_sweep.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I.prm ${CMAKE_SOURCE_DIR}/prm/mode_II.prm)
set_tests_properties(material_sweep PROPERTIES LABELS "scene;friction")

# The explicit solver (issue 14): Mode-I physics, the critical step, two ranks.
add_test(NAME scene_mode_I_explicit
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_mode_I_explicit.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(scene_mode_I_explicit PROPERTIES LABELS "scene;explicit")
add_test(NAME mpi_equals_serial_explicit
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equals_serial_explicit.py $<TARGET_FILE:ljcz>
                 ${CMAKE_SOURCE_DIR}/prm/mode_I.prm)
set_tests_properties(mpi_equals_serial_explicit PROPERTIES LABELS "mpi;explicit" PROCESSORS 2)
