# libFuzzer targets (`make fuzz`, scripts/fuzz.sh), built by clang with GONDOLA_FUZZ=ON: the
# libraries compiled with -fsanitize=fuzzer-no-link,address,undefined, each target linked with the
# fuzzer's main. Only decoders that do not include the IDL types can be built so (README.md).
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
