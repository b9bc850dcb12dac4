# libFuzzer targets (`make fuzz`, scripts/fuzz.sh), built by clang with GONDOLA_FUZZ=ON: the
# libraries compiled with -fsanitize=fuzzer-no-link,address,undefined, each target linked with the
# fuzzer's main.
add_executable(iso8601_fuzz iso8601_fuzz.cpp)
gondola_target_defaults(iso8601_fuzz)
target_link_options(iso8601_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(iso8601_fuzz PRIVATE gondola_sky)

# The deployment loader alone (schema, structure, values; no component types): its sources built
# here without gondola_runtime, which would bring the IDL types (README.md).
set(fuzz_xsd_cpp ${CMAKE_CURRENT_BINARY_DIR}/deployment_xsd.cpp)
add_custom_command(
  OUTPUT ${fuzz_xsd_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/deploy/deployment.xsd -DOUT=${fuzz_xsd_cpp}
          -DFUNCTION=deployment_xsd -P ${PROJECT_SOURCE_DIR}/runtime/embed_file.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/deploy/deployment.xsd ${PROJECT_SOURCE_DIR}/runtime/embed_file.cmake
  VERBATIM)
add_executable(deployment_fuzz deployment_fuzz.cpp ${fuzz_xsd_cpp}
  ${PROJECT_SOURCE_DIR}/runtime/deployment.cpp ${PROJECT_SOURCE_DIR}/runtime/deployment_schema.cpp
  ${PROJECT_SOURCE_DIR}/runtime/xml_reader.cpp ${PROJECT_SOURCE_DIR}/runtime/rate.cpp
  ${PROJECT_SOURCE_DIR}/runtime/fixed_text.cpp)
gondola_target_defaults(deployment_fuzz)
target_include_directories(deployment_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_options(deployment_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(deployment_fuzz PRIVATE LibXml2::LibXml2)

# The soak's fault files (soak/fault_plan.cpp) with the same loader sources.
add_executable(fault_plan_fuzz fault_plan_fuzz.cpp ${PROJECT_SOURCE_DIR}/soak/fault_plan.cpp
  ${PROJECT_SOURCE_DIR}/runtime/deployment.cpp ${PROJECT_SOURCE_DIR}/runtime/deployment_schema.cpp ${fuzz_xsd_cpp}
  ${PROJECT_SOURCE_DIR}/runtime/xml_reader.cpp ${PROJECT_SOURCE_DIR}/runtime/rate.cpp
  ${PROJECT_SOURCE_DIR}/runtime/fixed_text.cpp)
gondola_target_defaults(fault_plan_fuzz)
target_link_options(fault_plan_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(fault_plan_fuzz PRIVATE LibXml2::LibXml2)

# The targets below link the components, whose ports carry the IDL types: gondola_msgs is built
# as C++17 in this build (idl/CMakeLists.txt). They link the component libraries, not
# gondola_components, which would bring the DDS side (runtime/dds does not compile under clang
# with Fast DDS 2.9's headers).

# Scenario files (sim/closed_loop/scenario_file.cpp) checked against deploy/sim.xml's types.
add_executable(scenario_fuzz scenario_fuzz.cpp ${PROJECT_SOURCE_DIR}/sim/closed_loop/scenario_file.cpp
  ${PROJECT_SOURCE_DIR}/sim/closed_loop/scenario_player.cpp ${PROJECT_SOURCE_DIR}/sim/closed_loop/closed_loop_scorer.cpp
  ${PROJECT_SOURCE_DIR}/sim/closed_loop/pointing_score.cpp)
gondola_target_defaults(scenario_fuzz)
target_compile_definitions(scenario_fuzz PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(scenario_fuzz PRIVATE gondola_sim gondola_azimuth gondola_modes gondola_pivot gondola_elevation
  gondola_hwp gondola_sky_clock gondola_pointing)

# Parameter sets and commands decoded on board (runtime/task.cpp, the components' command checks).
add_executable(onboard_command_fuzz onboard_command_fuzz.cpp)
gondola_target_defaults(onboard_command_fuzz)
target_link_options(onboard_command_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(onboard_command_fuzz PRIVATE gondola_azimuth gondola_modes gondola_pivot gondola_elevation)

# The pointing solution fed by broken or hostile sensors (components/pointing/): a valid solution
# is always finite.
add_executable(pointing_fuzz pointing_fuzz.cpp)
gondola_target_defaults(pointing_fuzz)
target_link_options(pointing_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(pointing_fuzz PRIVATE gondola_pointing)
