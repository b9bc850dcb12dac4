# Closed-loop runs on simulated time, asserting SPEC.md §6 (each test runs minutes of simulated time).
add_executable(closed_loop_test closed_loop_test.cpp)
gondola_target_defaults(closed_loop_test)
target_compile_definitions(closed_loop_test PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(closed_loop_test PRIVATE gondola_app GTest::gtest_main)
gtest_discover_tests(closed_loop_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS integration)

# The ground tools (gondola topic|cmd|param) against `gondola run` of tests/data/ground-pcm.xml (DDS domain 186).
add_executable(ground_tools_test ground_tools_test.cpp)
gondola_target_defaults(ground_tools_test)
target_compile_definitions(ground_tools_test PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GONDOLA_BIN="$<TARGET_FILE:gondola>")
target_link_libraries(ground_tools_test PRIVATE gondola_runtime_dds nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
add_dependencies(ground_tools_test gondola)
gtest_discover_tests(ground_tools_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS integration RUN_SERIAL TRUE)

# gondola launch with real processes (fork/exec of build/gondola; private DDS domains 201..205).
add_executable(launcher_test launcher_test.cpp)
gondola_target_defaults(launcher_test)
target_compile_definitions(launcher_test PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GONDOLA_BIN="$<TARGET_FILE:gondola>")
target_link_libraries(launcher_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(launcher_test gondola)
gtest_discover_tests(launcher_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS integration RUN_SERIAL TRUE)

# The command line's answers to bad input (exit status 2 and the message), running build/gondola.
add_executable(cli_errors_test cli_errors_test.cpp)
gondola_target_defaults(cli_errors_test)
target_compile_definitions(cli_errors_test PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GONDOLA_BIN="$<TARGET_FILE:gondola>")
target_link_libraries(cli_errors_test PRIVATE GTest::gmock GTest::gtest_main)
add_dependencies(cli_errors_test gondola)
gtest_discover_tests(cli_errors_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS integration)
