# The command line: one file per subcommand, calling the libraries.
add_library(gondola_app STATIC
  cli.cpp
  cmd_bench.cpp
  cmd_coverage.cpp
  cmd_cmd.cpp
  cmd_describe.cpp
  cmd_ground.cpp
  cmd_launch.cpp
  cmd_param.cpp
  cmd_lifecycle.cpp
  cmd_preview.cpp
  cmd_record.cpp
  cmd_replay.cpp
  cmd_run.cpp
  cmd_security.cpp
  cmd_sky.cpp
  cmd_soak.cpp
  cmd_sweep.cpp
  cmd_topic.cpp
  commands.cpp
  preview_elevation.cpp
  preview_scan.cpp)
gondola_target_defaults(gondola_app)
target_link_libraries(gondola_app PUBLIC gondola_process gondola_components gondola_coverage gondola_previews gondola_report
  gondola_runtime_dds gondola_soak gondola_ground gondola_ground_archive nlohmann_json::nlohmann_json)
# The page `gondola ground` serves unless --web-root says otherwise (ground/web builds it).
target_compile_definitions(gondola_app PRIVATE GONDOLA_WEB_ROOT="${CMAKE_BINARY_DIR}/ground/web/dist")

add_executable(gondola main.cpp)
gondola_target_defaults(gondola)
target_link_libraries(gondola PRIVATE gondola_app)
set_target_properties(gondola PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
