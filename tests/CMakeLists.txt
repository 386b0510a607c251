find_package(GTest REQUIRED)
include(GoogleTest)

# core/ must stay free of middleware (DESIGN.md §1).
add_test(NAME core_has_no_middleware
         COMMAND sh -c "! grep -rnE '#include *[<\"](fastdds/|fastrtps/|fastcdr/|yaml-cpp/|dds/)|PubSubTypes' ${PROJECT_SOURCE_DIR}/core")

function(gpmppi_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest gpmppi::flags)
  if(NOT source MATCHES "zero_copy")
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
endfunction()

# unit: logic without a DDS participant
gpmppi_test(params_test unit/params_test.cpp gpmppi::runtime)
gpmppi_test(launch_file_test unit/launch_file_test.cpp gpmppi::runtime)
gpmppi_test(shm_cleaner_test unit/shm_cleaner_test.cpp gpmppi::runtime)
gtest_discover_tests(params_test)
gtest_discover_tests(launch_file_test)
gtest_discover_tests(shm_cleaner_test)
add_test(NAME msg_files_match_idl
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/msg_files_test.py ${PROJECT_SOURCE_DIR}/idl)

# integration: components over real DDS in one process (unique domain per test)
gpmppi_test(message_layout_test integration/message_layout_test.cpp gpmppi::runtime)
gtest_discover_tests(message_layout_test)
gpmppi_test(zero_copy_test integration/zero_copy_test.cpp gpmppi::runtime)
add_test(NAME zero_copy_test COMMAND zero_copy_test)
set_tests_properties(zero_copy_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 120)

add_subdirectory(system)
