# A test of the system as its users run it, built after build/gondola (GONDOLA_BIN) and reading
# the source tree (GONDOLA_SOURCE_DIR); PROPERTIES adds ctest properties (RUN_SERIAL for tests
# that start deployments on fixed DDS domains).
function(gondola_integration_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${name}.cpp)
  gondola_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE GONDOLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GONDOLA_BIN="$<TARGET_FILE:gondola>")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  add_dependencies(${name} gondola)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS integration ${T_PROPERTIES})
endfunction()

# Closed-loop runs on simulated time, asserting docs/control-system.md §6 (each test runs minutes of
# simulated time).
gondola_integration_test(closed_loop_test TIMEOUT 600 LIBS gondola_components)
gondola_integration_test(pointing_closed_loop_test TIMEOUT 600 LIBS gondola_components PROPERTIES COST 800)

# The ground tools (gondola topic|cmd|param) against `gondola run` of tests/data/ground-pcm.xml (DDS domain 186).
gondola_integration_test(ground_tools_test TIMEOUT 120 LIBS gondola_runtime_dds nlohmann_json::nlohmann_json
                         PROPERTIES RUN_SERIAL TRUE)

# Faults seen and resumed with the ground tools, against `gondola run` of tests/data/fault-pcm.xml (DDS domain 189).
gondola_integration_test(fault_tools_test TIMEOUT 180 LIBS gondola_runtime_dds nlohmann_json::nlohmann_json
                         PROPERTIES RUN_SERIAL TRUE)

# gondola launch with real processes (fork/exec of build/gondola; private DDS domains 201..206 and 212).
gondola_integration_test(launcher_test TIMEOUT 300 LIBS nlohmann_json::nlohmann_json PROPERTIES RUN_SERIAL TRUE)

# The command line's answers to bad input (exit status 2 and the message), running build/gondola.
gondola_integration_test(cli_errors_test TIMEOUT 120)
# gondola sweep: a small grid of sine-scan-short cases, and the sweeps refused before a case runs.
gondola_integration_test(sweep_test TIMEOUT 300 LIBS nlohmann_json::nlohmann_json)

# `gondola describe` and the READMEs' parameter tables against the code.
gondola_integration_test(describe_test TIMEOUT 60)

# `gondola bench latency` at 2 kHz for 1.5 s a path (DDS domain 211): samples on every path, none
# lost, the report's keys; never a latency bound. RUN_SERIAL: its streams beside other tests would
# measure them, not the bench.
gondola_integration_test(bench_latency_test TIMEOUT 120 LIBS nlohmann_json::nlohmann_json PROPERTIES RUN_SERIAL TRUE)

# DDS Security (gondola security init, launch --security) on DDS domains 209 (secure) and 210
# (unsecured, for the capture's control), with a tcpdump capture on loopback and the Cyclone DDS
# peer of tests/interop as a participant without identity, and rogue_commander: the read-only
# identity with permissions signed by a CA of its own.
gondola_integration_test(security_test TIMEOUT 240 LIBS nlohmann_json::nlohmann_json PROPERTIES RUN_SERIAL TRUE)
add_executable(rogue_commander rogue_commander.cpp)
gondola_target_defaults(rogue_commander)
target_link_libraries(rogue_commander PRIVATE gondola_msgs)
target_compile_definitions(security_test PRIVATE CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>"
                           ROGUE_COMMANDER="$<TARGET_FILE:rogue_commander>")
add_dependencies(security_test cyclone_peer rogue_commander)

# Simulated time across processes (gondola launch --sim-time) on DDS domains 214-216: bit for bit
# the single-process run, twice; a process killed mid-run stops the others, naming it.
gondola_integration_test(lockstep_test TIMEOUT 300 LIBS nlohmann_json::nlohmann_json PROPERTIES RUN_SERIAL TRUE)

# gondola record and gondola replay around `gondola launch` of deploy/sim-distributed.xml (60 s of
# sine-scan-short on DDS domain 61, the replay at twice the pace onto 62): the archive read back with getdata against
# `gondola topic echo`, and the replay's values and spacing (medians and means of ~300 intervals,
# which hold beside other tests). COST: the longest tests start first, beside the short ones,
# rather than alone at the end (make test's 20 minutes).
gondola_integration_test(record_replay_test TIMEOUT 300 LIBS gondola_ground_archive nlohmann_json::nlohmann_json
                         PROPERTIES COST 1000)

# The ground station: gondola launch of deploy/sim-distributed.xml, gondola ground beside it, its
# HTTP commanding and the dashboard in headless Chromium (DDS domain 57, port 18157).
gondola_integration_test(ground_station_test TIMEOUT 400 LIBS nlohmann_json::nlohmann_json PROPERTIES COST 900)
target_compile_definitions(ground_station_test PRIVATE GONDOLA_BUILD_DIR="${CMAKE_BINARY_DIR}")
