# The ground station (README.md): libraries the ground's commands link.
add_subdirectory(archive)
