# System tests run the gpmppi binary as users do. gpmppi_system_test(name timeout lock libs...):
# lock is the ctest RESOURCE_LOCK (dev_shm for tests that use this machine's /dev/shm, none).
function(gpmppi_system_test name timeout lock)
  add_executable(${name} ${name}.cpp)
  if(lock STREQUAL "dev_shm")
    target_sources(${name} PRIVATE ../support/shm_cleanup.cpp)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main gpmppi::flags)
  target_compile_definitions(${name} PRIVATE GPMPPI_BIN="$<TARGET_FILE:gpmppi>"
                             GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} gpmppi)
  if(lock STREQUAL "none")
    gtest_discover_tests(${name} PROPERTIES TIMEOUT ${timeout})
  else()
    gtest_discover_tests(${name} PROPERTIES RESOURCE_LOCK ${lock} TIMEOUT ${timeout})
  endif()
endfunction()

gpmppi_system_test(launch_system_test 600 dev_shm gpmppi::runtime)
gpmppi_system_test(recording_system_test 600 dev_shm gpmppi::recording gpmppi::ros2_bridge
                   nlohmann_json::nlohmann_json)
gpmppi_system_test(closed_loop_test 900 dev_shm gpmppi::runtime)
gpmppi_system_test(two_hosts_test 600 dev_shm gpmppi::runtime)
gpmppi_system_test(security_test 600 dev_shm gpmppi::runtime)
gpmppi_system_test(fault_table_test 600 dev_shm gpmppi::runtime)
gpmppi_system_test(cdr_corpus_test 600 dev_shm gpmppi::runtime)
# A campaign on a single-node Slurm cluster the test starts (munged, slurmctld, slurmd on loopback).
add_test(NAME SlurmCampaign.FourArrayTasksMergeIntoTheWholeRunsCsv
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh $<TARGET_FILE:gpmppi>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmCampaign.FourArrayTasksMergeIntoTheWholeRunsCsv PROPERTIES TIMEOUT 900)
