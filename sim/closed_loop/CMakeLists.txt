# Closed-loop simulation instruments: scenario files and player, the scorer, the ring-down fit,
# and the run observer that attaches them and writes the closed-loop report and figures.
gondola_component(gondola_closed_loop LIBS Eigen3::Eigen gondola_process gondola_pivot gondola_hwp gondola_pointing gondola_report
  SOURCES
  closed_loop_report.cpp
  closed_loop_run.cpp
  closed_loop_scorer.cpp
  loop_monitor.cpp
  oscillation_fit.cpp
  pointing_score.cpp
  scenario_file.cpp
  scenario_player.cpp
  science_report.cpp)
