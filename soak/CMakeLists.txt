# The fault-injection soak (gondola soak): fault plans, two hosts of network namespaces, the
# watchers, the rogue ground, and what the faults did.
add_library(gondola_soak STATIC
  analysis.cpp
  fault_plan.cpp
  figure.cpp
  host_stall_probe.cpp
  rogue.cpp
  signals.cpp
  soak_run.cpp
  two_hosts.cpp
  watch.cpp)
gondola_target_defaults(gondola_soak)
target_link_libraries(gondola_soak PUBLIC gondola_closed_loop gondola_process gondola_report gondola_runtime_dds nlohmann_json::nlohmann_json)
