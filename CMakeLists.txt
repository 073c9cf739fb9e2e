cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT CMAKE_BUILD_TYPE)
  # Timings and the CI budget assume optimised code; Debug is one -D away.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(ljcz LANGUAGES CXX)

foreach(feature MPI P4EST TRILINOS UMFPACK LAPACK)
  if(NOT DEAL_II_WITH_${feature})
    message(FATAL_ERROR "ljcz needs deal.II built with ${feature}")
  endif()
endforeach()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# One library with everything reusable: laws register themselves from static
# objects, so it is shared (a static archive would drop unreferenced plugins).
# MUMPS (Debian's libmumps-dev, the MPI build deal.II's PETSc uses) for its
# Schur complement, which neither the deal.II nor the Trilinos interface offers.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h PATHS /usr/include NO_DEFAULT_PATH)
find_library(DMUMPS_LIBRARY NAMES dmumps)
find_library(MUMPS_COMMON_LIBRARY NAMES mumps_common)
if(NOT MUMPS_INCLUDE_DIR OR NOT DMUMPS_LIBRARY OR NOT MUMPS_COMMON_LIBRARY)
  message(FATAL_ERROR "MUMPS not found: install libmumps-dev (scripts/install-dependencies.sh)")
endif()

file(GLOB_RECURSE LJCZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM LJCZ_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc
     ${CMAKE_SOURCE_DIR}/source/scene_list_header.cc)
add_library(ljcz_core SHARED ${LJCZ_SOURCES})
target_include_directories(ljcz_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(ljcz_core PRIVATE ${MUMPS_INCLUDE_DIR})
target_link_libraries(ljcz_core ${DMUMPS_LIBRARY} ${MUMPS_COMMON_LIBRARY})
deal_ii_setup_target(ljcz_core)

# The executable does not link deal.II: it answers --help itself, with the scene list
# written into a header at build time, and loads libljcz_core (found through its run
# path) for everything else. Loading deal.II's libraries is most of a second.
add_executable(ljcz_scene_list source/scene_list_header.cc)
target_link_libraries(ljcz_scene_list ljcz_core)
deal_ii_setup_target(ljcz_scene_list)
set(LJCZ_GENERATED ${CMAKE_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${LJCZ_GENERATED}/ljcz_scene_list.h
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${LJCZ_GENERATED}
                   COMMAND ljcz_scene_list ${LJCZ_GENERATED}/ljcz_scene_list.h
                   DEPENDS ljcz_scene_list
                   COMMENT "Listing the scenes for ljcz --help")
add_executable(ljcz source/main.cc ${LJCZ_GENERATED}/ljcz_scene_list.h)
target_include_directories(ljcz PRIVATE ${CMAKE_SOURCE_DIR}/include ${LJCZ_GENERATED})
target_compile_definitions(ljcz PRIVATE LJCZ_CORE_LIBRARY="$<TARGET_FILE_NAME:ljcz_core>")
target_link_libraries(ljcz ${CMAKE_DL_LIBS})
set_target_properties(ljcz PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:ljcz_core>")
add_dependencies(ljcz ljcz_core)

enable_testing()
# The tests' interpreter: the python3 on the PATH, resolved once to the program it starts.
# A version manager's python3 is a shim (pyenv's: a shell script, 0.3 s a start), which
# ctest would otherwise pay at every test.
find_program(LJCZ_PYTHON_ON_PATH python3)
if(LJCZ_PYTHON_ON_PATH)
  execute_process(COMMAND ${LJCZ_PYTHON_ON_PATH} -c "import sys; print(sys.executable)"
                  OUTPUT_VARIABLE LJCZ_PYTHON OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
if(NOT LJCZ_PYTHON)
  message(FATAL_ERROR "the tests need python3 on the PATH (scripts/install-dependencies.sh)")
endif()
# Each test's MPI processes keep their Open MPI session directory under a base of their own.
# Under one shared base, processes of tests that ctest -j2 runs at once share it, and one
# that ends can remove it under another that starts ("MPI_Init_thread ... on a NULL
# communicator", session_dir.c: No such file or directory; seen once in a suite run).
# Called at the end of every directory that adds tests.
function(ljcz_separate_mpi_sessions)
  get_property(directory_tests DIRECTORY PROPERTY TESTS)
  foreach(test_name ${directory_tests})
    set(session_base ${CMAKE_BINARY_DIR}/mpi-sessions/${test_name})
    file(MAKE_DIRECTORY ${session_base})
    set_property(TEST ${test_name} APPEND
                 PROPERTY ENVIRONMENT "OMPI_MCA_orte_tmpdir_base=${session_base}")
  endforeach()
endfunction()
add_subdirectory(tests)
add_subdirectory(benchmarks)
add_subdirectory(tutorials)
