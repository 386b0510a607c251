add_executable(launch_system_test launch_system_test.cpp ../support/shm_cleanup.cpp)
target_include_directories(launch_system_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(launch_system_test PRIVATE gpmppi::runtime GTest::gtest GTest::gtest_main gpmppi::flags)
target_compile_definitions(launch_system_test PRIVATE GPMPPI_BIN="$<TARGET_FILE:gpmppi>"
                           GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(launch_system_test gpmppi)
gtest_discover_tests(launch_system_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 600)

add_executable(recording_system_test recording_system_test.cpp ../support/shm_cleanup.cpp)
target_include_directories(recording_system_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(recording_system_test PRIVATE gpmppi::recording GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json gpmppi::flags)
target_compile_definitions(recording_system_test PRIVATE GPMPPI_BIN="$<TARGET_FILE:gpmppi>"
                           GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(recording_system_test gpmppi)
gtest_discover_tests(recording_system_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 600)

add_executable(closed_loop_test closed_loop_test.cpp ../support/shm_cleanup.cpp)
target_include_directories(closed_loop_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(closed_loop_test PRIVATE gpmppi::runtime GTest::gtest GTest::gtest_main
                      gpmppi::flags)
target_compile_definitions(closed_loop_test PRIVATE GPMPPI_BIN="$<TARGET_FILE:gpmppi>"
                           GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(closed_loop_test gpmppi)
gtest_discover_tests(closed_loop_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 900)

add_executable(two_hosts_test two_hosts_test.cpp)
target_include_directories(two_hosts_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(two_hosts_test PRIVATE gpmppi::runtime GTest::gtest GTest::gtest_main
                      gpmppi::flags)
target_compile_definitions(two_hosts_test PRIVATE GPMPPI_BIN="$<TARGET_FILE:gpmppi>"
                           GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(two_hosts_test gpmppi)
gtest_discover_tests(two_hosts_test PROPERTIES TIMEOUT 600)
