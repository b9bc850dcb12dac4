# Benchmarks (Google Benchmark): `make bench` runs them. Not tests: numbers, not assertions.
add_executable(gondola_bench executor_bench.cpp)
gondola_target_defaults(gondola_bench)
target_link_libraries(gondola_bench PRIVATE gondola_runtime benchmark::benchmark)
add_executable(sky_bench sky_bench.cpp)
gondola_target_defaults(sky_bench)
target_link_libraries(sky_bench PRIVATE gondola_sky_clock benchmark::benchmark)
add_executable(plant_bench plant_bench.cpp)
gondola_target_defaults(plant_bench)
target_link_libraries(plant_bench PRIVATE gondola_sim benchmark::benchmark)

add_executable(closed_loop_bench closed_loop_bench.cpp)
gondola_target_defaults(closed_loop_bench)
target_compile_definitions(closed_loop_bench PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(closed_loop_bench PRIVATE gondola_components benchmark::benchmark)

# Not a benchmark: turns one run's measurements into docs/performance.md (scripts/performance-report.sh).
add_executable(performance_report performance_report.cpp)
gondola_target_defaults(performance_report)
target_link_libraries(performance_report PRIVATE nlohmann_json::nlohmann_json)
