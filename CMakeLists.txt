cmake_minimum_required(VERSION 3.25)
project(gondola VERSION 0.1 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are for our own code; generated IDL code gets its own (quieter) flags in idl/.
set(GONDOLA_WARNINGS -Wall -Wextra)

# `make test-sanitize`: every target (the generated IDL code too) under sanitizers, e.g.
# -DGONDOLA_SANITIZE=address,undefined, or thread. Any finding stops the process (and fails its test).
set(GONDOLA_SANITIZE "" CACHE STRING "sanitizers for every target: address,undefined | thread; empty: none")
if(GONDOLA_SANITIZE)
  add_compile_options(-fsanitize=${GONDOLA_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GONDOLA_SANITIZE})
endif()
# Benchmarks measure; a sanitized build need not build them.
option(GONDOLA_BENCHMARKS "build bench/" ON)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(LibXml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_program(FASTDDSGEN fastddsgen REQUIRED)

enable_testing()
include(GoogleTest)
include(cmake/gondola_component.cmake)

# Everything that links gondola code goes through this, so flags stay in one place.
function(gondola_target_defaults target)
  target_compile_options(${target} PRIVATE ${GONDOLA_WARNINGS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(idl)
add_subdirectory(runtime)
add_subdirectory(report)
add_subdirectory(sky)
add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(sim/closed_loop)
add_subdirectory(science)
add_subdirectory(previews)
gondola_components_finish()
add_subdirectory(app)
add_subdirectory(tests)
if(GONDOLA_BENCHMARKS)
  add_subdirectory(bench)
endif()
