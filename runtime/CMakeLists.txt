add_library(gondola_runtime STATIC
  assembly.cpp
  bridge_plan.cpp
  lockstep_plan.cpp
  component.cpp
  deployment.cpp
  deployment_schema.cpp
  describe.cpp
  events.cpp
  fixed_text.cpp
  histogram.cpp
  parameter.cpp
  rate.cpp
  registry.cpp
  rt_executor.cpp
  cpu_placement.cpp
  doorbell.cpp
  machine_time.cpp
  sim_executor.cpp
  task.cpp
  type_name.cpp
  xml_reader.cpp)
gondola_target_defaults(gondola_runtime)
target_link_libraries(gondola_runtime PUBLIC gondola_msgs Threads::Threads LibXml2::LibXml2)

# deploy/deployment.xsd is compiled in, so every build validates deployments without looking for it.
set(GONDOLA_DEPLOYMENT_XSD_CPP ${CMAKE_CURRENT_BINARY_DIR}/deployment_xsd.cpp)
add_custom_command(
  OUTPUT ${GONDOLA_DEPLOYMENT_XSD_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/deploy/deployment.xsd -DOUT=${GONDOLA_DEPLOYMENT_XSD_CPP}
          -DFUNCTION=deployment_xsd -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/deploy/deployment.xsd ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "Embedding deploy/deployment.xsd"
  VERBATIM)
target_sources(gondola_runtime PRIVATE ${GONDOLA_DEPLOYMENT_XSD_CPP})

# Only this library talks to Fast DDS (docs/architecture.md, "Layout and dependencies"); components
# link gondola_runtime alone.
add_library(gondola_runtime_dds STATIC dds/bridge.cpp dds/glue.cpp dds/participant.cpp dds/security.cpp
  dds/discovery.cpp dds/dynamic_flat.cpp dds/dynamic_json.cpp dds/telemetry_feed.cpp dds/telemetry_publisher.cpp
  dds/lockstep.cpp dds/rate_meter.cpp dds/raw_ping_pong.cpp dds/tools_command.cpp dds/tools_topic.cpp)
gondola_target_defaults(gondola_runtime_dds)
target_link_libraries(gondola_runtime_dds PUBLIC gondola_runtime fastrtps fastcdr gondola_dds_types)

add_subdirectory(process)
