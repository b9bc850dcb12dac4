# Processes of a deployment: the runner (one process on simulated or real time, with its report),
# the launcher (every process as an OS process, supervised), the checks before start, and the
# timing probes. Knows no application: observers (run_observer.hpp) attach to a run.
add_library(gondola_process STATIC
  bench_gaps.cpp
  bench_latency.cpp
  bench_latency_peer.cpp
  bench_steal.cpp
  bench_timing.cpp
  child_process.cpp
  deployment_check.cpp
  latency_components.cpp
  launcher.cpp
  report_json.cpp
  runner.cpp
  security_init.cpp
  timing_reference.cpp)
gondola_target_defaults(gondola_process)
target_link_libraries(gondola_process PUBLIC gondola_runtime gondola_runtime_dds nlohmann_json::nlohmann_json)
