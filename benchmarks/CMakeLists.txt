# Throughput of the cohesive laws (evaluations per second on one core). Built,
# not registered with ctest: run `law_throughput <output directory>` by hand.
add_executable(law_throughput ${CMAKE_CURRENT_SOURCE_DIR}/law_throughput.cc)
target_link_libraries(law_throughput ljcz_core)
deal_ii_setup_target(law_throughput)

ljcz_separate_mpi_sessions()
