# The short soak under faults (real time, real processes over DDS across two network namespaces),
# bounded and self-stopping: about 5 minutes.
add_executable(soak_test soak_test.cpp)
gondola_target_defaults(soak_test)
target_compile_definitions(soak_test PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GONDOLA_BUILD_DIR="${CMAKE_BINARY_DIR}"
                           GONDOLA_BIN="$<TARGET_FILE:gondola>")
target_link_libraries(soak_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(soak_test gondola)
gtest_discover_tests(soak_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 480 LABELS soak RUN_SERIAL TRUE)
