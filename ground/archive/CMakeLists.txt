# The ground's archive: getdata dirfiles written from the telemetry feed's flat samples, and read
# back for a replay (README.md).
pkg_check_modules(GETDATA REQUIRED IMPORTED_TARGET getdata)
add_library(gondola_ground_archive STATIC
  archive_index.cpp
  dirfile_reader.cpp
  dirfile_recorder.cpp
  field_naming.cpp
  text_lines.cpp)
gondola_target_defaults(gondola_ground_archive)
# getdata's C++ binding (getdata++) sits on its C library; pkg-config names only the latter.
target_link_libraries(gondola_ground_archive PUBLIC getdata++ PkgConfig::GETDATA nlohmann_json::nlohmann_json Threads::Threads)
