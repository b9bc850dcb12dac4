# The ground station (ground/README.md). civetweb's CMake package config is broken without the
# `civetweb` package, so it is found by hand.
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)

add_library(gondola_ground STATIC command_desk.cpp ground_model.cpp limits.cpp mode_commands.cpp station.cpp)
gondola_target_defaults(gondola_ground)
target_include_directories(gondola_ground PRIVATE ${CIVETWEB_INCLUDE_DIR})
target_link_libraries(gondola_ground PUBLIC gondola_runtime_dds gondola_components nlohmann_json::nlohmann_json tinyxml2
  PRIVATE ${CIVETWEB_LIBRARY})

# the archive: getdata dirfiles (gondola record, replay, ground --record)
add_subdirectory(archive)

# the dashboard it serves (GONDOLA_WEB_DIST, the default --web-root)
add_subdirectory(web)
