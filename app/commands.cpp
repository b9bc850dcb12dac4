#include "app/commands.hpp"

namespace gondola::app {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"run", "run a deployment (or one process of it) on simulated or real time",
       "usage: gondola run DEPLOY.xml [--scenario NAME] [--duration S] [--out DIR] [--realtime] [--process NAME]\n"
       "                  [--sim-time] [--domain N] [--no-dds] [--quiet]\n"
       "  --scenario NAME a scenario of sim/scenarios/ (or a file): timed commands, parameters, duration\n"
       "  --duration S   how long to run (simulated or wall seconds; default: the scenario's, else 10)\n"
       "  --out DIR      write DIR/report.json (and figures, where the run makes them)\n"
       "  --realtime     run on the real-time executor against the wall clock (default: simulated time)\n"
       "  --process NAME run only that process of the deployment\n"
       "  --sim-time     with --process: simulated time in lockstep with the deployment's other processes\n"
       "                 over DDS (what gondola launch --sim-time starts in each; docs/lockstep.md)\n"
       "  --domain N     DDS domain (real time, --sim-time; default: the deployment's)\n"
       "  --security DIR DDS Security directory (real time; default: the deployment's security=, else off)\n"
       "  --no-dds       real time without the DDS bridge (no cross-process ports, telemetry or commands)\n"
       "  --restarted N  set by gondola launch on its N-th restart of the process: every component starts\n"
       "                 in safe until resumed (gondola resume NAME)\n"
       "  --quiet        no progress or event lines on stderr",
       cmd_run},
      {"launch", "start every process of a deployment as its own OS process, supervised",
       "usage: gondola launch DEPLOY.xml [--duration S] [--out DIR] [--host NAME] [--domain N] [--scenario NAME]\n"
       "                     [--sim-time] [--stop-timeout S] [--probe S] [--quiet]\n"
       "  runs `gondola run DEPLOY.xml --process P --realtime` for each <process> (or each of --host NAME),\n"
       "  forwards their stderr as [P] lines, stops them in reverse order on SIGINT/SIGTERM (SIGKILL after\n"
       "  --stop-timeout), restarts them as their restart= policy says (after 0.5 s, doubling up to 8 s;\n"
       "  a restarted process comes back with every component in safe), and writes DIR/report.json\n"
       "  (default DIR: launch-out) with each process's report and exit status.\n"
       "  --sim-time   every process on simulated time, advancing in lockstep over DDS: the numbers of\n"
       "               `gondola run` of the same graph, bit for bit, as fast as the slowest allows; a\n"
       "               process that ends early stops the run, which then has no result (docs/lockstep.md)\n"
       "  --domain N   DDS domain for every process, so that launches side by side never meet\n"
       "  --security DIR  DDS Security for every process (gondola security init; default: the deployment's)\n"
       "  --probe S    first run a bare task like the fastest real-time one (gondola bench timing) and\n"
       "               cyclictest, S s each, and print the deployment's timing against theirs",
       cmd_launch},
      {"check", "validate a deployment without running it",
       "usage: gondola check DEPLOY.xml\n  prints 'ok' or every problem with file:line, and exits 2 on problems",
       cmd_check},
      {"describe", "what a component type offers: ports, typed parameters, events",
       "usage: gondola describe TYPE... | --all [--markdown]\n"
       "       gondola describe --readmes DIR [--check]\n"
       "  TYPE        a component type of a deployment's type= (e.g. ReactionWheelLoop)\n"
       "  --markdown  Markdown tables instead of text\n"
       "  --readmes   rewrite the parameter table each README.md under DIR holds between markers\n"
       "              (<!-- parameters of TYPE: ... -->); with --check, change nothing and exit 1 if\n"
       "              a table differs from the code or a type has no table",
       cmd_describe},
      {"bench", "timing probes: `gondola bench timing --rate 13000 --seconds 10 --json`, `gondola bench latency`",
       "usage: gondola bench timing [--rate HZ] [--seconds S] [--priority P] [--cpu N] [--spin-us US] [--json]\n"
       "       gondola bench gaps [--cpu N] [--seconds S] [--threshold-us US] [--json]\n"
       "       gondola bench steal [--cpu N] [--burst-ms B] [--every-ms P] [--seconds S] [--regular] [--json]\n"
       "       gondola bench latency [--rate HZ] [--seconds S] [--pinned [--cpu N]] [--domain N] [--qos FILE] [--json]\n"
       "  timing  runs one empty periodic task on the real-time executor and reports wake-up lateness,\n"
       "          execution time and slips (compare with: cyclictest -m -p 80 -i 77 -D 10)\n"
       "  gaps    reads the clock in a tight loop on CPU N (default 1) and counts the gaps longer than\n"
       "          US (default 5): what the machine itself (interrupts, the VM's host) takes from that CPU\n"
       "  steal   takes CPU N (default 1) away as a VM's host does: a SCHED_FIFO 99 thread there spins\n"
       "          B ms (default 3) at a random point of every P ms (default 50; --regular: at its start),\n"
       "          to run a deployment or a soak under a busy host on purpose (needs root)\n"
       "  latency one-way latency between two processes: a component's output port at HZ (default 13000)\n"
       "          through gondola's DDS bridges to another process's input port, then a raw Fast DDS\n"
       "          ping-pong (half the round trip) with the same type and QoS; S s each (default 10).\n"
       "          p50/p99/max, samples sent/received/lost (from sequence numbers), the ratio gondola/raw\n"
       "          at p50; a summary on stderr. --pinned: also with the source's task pinned to CPU N\n"
       "          (default the last), its port polled every 1 ms. --domain: default one per run (100..179);\n"
       "          --qos: default deploy/qos.xml",
       cmd_bench},
      {"topic", "a running deployment's topics: `gondola topic list | echo TOPIC | hz TOPIC`",
       "usage: gondola topic list [--domain N] [--seconds S] [--verbose]\n"
       "       gondola topic echo TOPIC [--domain N] [--count K] [--seconds S] [--discovery S]\n"
       "       gondola topic hz TOPIC [--domain N] [--seconds S] [--discovery S]\n"
       "  list   discovers for up to S s (default 3; stops once quiet) and prints each topic with its type,\n"
       "         reliability and the processes writing and reading it (--verbose: every endpoint)\n"
       "  echo   prints each sample as one JSON line with its field names, read with the topic's own type;\n"
       "         stops after K samples (default: no limit), S seconds or Ctrl-C\n"
       "  hz     once a second and at the end: arrival rate, min/max/std of the interval, samples received and\n"
       "         lost (gaps in the writers' header.seq); runs S seconds (default: until Ctrl-C)\n"
       "  --domain N     DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (gondola security init; default identity ground-readonly)\n"
       "  --discovery S  how long echo and hz wait for the topic to appear (default 5)\n"
       "  examples: gondola topic list --domain 17\n"
       "            gondola topic echo tlm/filter/out --domain 17 --count 3\n"
       "            gondola topic hz source/out --domain 17 --seconds 5",
       cmd_topic},
      {"record", "archive a running deployment's telemetry as a getdata dirfile: `gondola record --domain 51 DIR`",
       "usage: gondola record DIR [--domain N] [--seconds S] [--progress S]\n"
       "  subscribes to every topic the ground reads (tlm/*, gondola/heartbeat, timing, links, events,\n"
       "  parameter_ack, */ack) as discovery finds it and writes DIR (new, or empty) as a getdata dirfile:\n"
       "  one FLOAT64 RAW field per number member, per topic (per process, task or link for heartbeat,\n"
       "  timing and links) and a <stream>_time field (UNIX seconds at arrival). Beside it: fields.tsv\n"
       "  (field, topic, instance, member, unit), texts.tsv (text members when they change), events.log,\n"
       "  commands.log and index.json (ground/archive/README.md). Flushed every 0.25 s: kst2 plots it live:\n"
       "    kst2 DIR -x tlm_az_telemetry_time -y tlm_az_telemetry__rate_error_dps\n"
       "  Stops on SIGINT/SIGTERM or after --seconds S; progress every --progress S (default 5) on stderr.\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (default identity ground-readonly)",
       cmd_record},
      {"replay", "publish an archive (gondola record) back onto DDS at its recorded pace: `gondola replay DIR --domain 61`",
       "usage: gondola replay DIR [--domain N] [--speed X] [--from T] [--to T] [--wait S] [--progress S]\n"
       "  every sample of DIR on its topic with its own type, spaced as it arrived when recorded (divided\n"
       "  by --speed X, default 1, 0.01..1000), from --from T to --to T seconds after the archive's first\n"
       "  sample (default: all). Waits up to --wait S (default 5) for a reader of every topic first. Text\n"
       "  members come from texts.tsv; members the archive does not hold keep their defaults.\n"
       "  Replay onto a domain where no deployment runs: its heartbeats and telemetry would mix.\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (the identity must be allowed to publish the topics)",
       cmd_replay},
      {"cmd", "a ground command and its acknowledgement: `gondola cmd mode stop --to modes`",
       "usage: gondola cmd mode stop|goto|sine_scan|science_scan [mode options] --to COMPONENT [--domain N]\n"
       "                        [--timeout S]\n"
       "       gondola cmd pivot-mode velocity|torque [--confirm] --to COMPONENT [--domain N] [--timeout S]\n"
       "       gondola cmd elevation clear-abort --to COMPONENT [--domain N] [--timeout S]\n"
       "  mode        a ModeCommand to cmd/COMPONENT.command, answered on COMPONENT.ack (ObservingModes)\n"
       "    goto       --az DEG --el DEG [--accel DPS2 (0: the goto_accel_dps2 parameter)]\n"
       "    sine_scan  --center DEG --amplitude DEG --accel DPS2 --el DEG\n"
       "               [--el-step DEG --el-step-every N [--el-step-count N]]\n"
       "    science_scan  [--accel DPS2 (0: science_accel_dps2)] [--el-step-every N (0: science_el_every)];\n"
       "               the sky box, elevations and step are the component's parameters (gondola param set)\n"
       "  elevation   an ElevationCommand to cmd/COMPONENT.command, answered on COMPONENT.ack (ElevationDrive):\n"
       "              clear-abort leaves a twist abort (refused while the twist is still out of its limit)\n"
       "  pivot-mode  a PivotModeCommand to cmd/COMPONENT.mode_command, answered on COMPONENT.ack (PivotLoop);\n"
       "              a switch takes effect only when repeated with --confirm: the first request is answered\n"
       "              'confirmation required' (exit 1) and arms the switch\n"
       "  Waits until the command topic has a reader (never writes into the void), writes once with a fresh\n"
       "  command_id and prints the answer. Exit status: 0 accepted, 1 refused (with the reason), 3 no answer\n"
       "  within --timeout S (default 5).\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (gondola security init; default identity ground)\n"
       "  examples: gondola cmd mode sine_scan --center 225 --amplitude 45 --accel 0.8 --el 35 --to modes --domain 51\n"
       "            gondola cmd mode goto --az 200 --el 40 --to modes\n"
       "            gondola cmd pivot-mode torque --to pivot; gondola cmd pivot-mode torque --confirm --to pivot",
       cmd_cmd},
      {"param", "set a parameter of a running component: `gondola param set modes max_accel_dps2 0.9`",
       "usage: gondola param set COMPONENT NAME VALUE [--domain N] [--timeout S]\n"
       "  a ParameterSet on gondola/parameter_set; the process owning COMPONENT applies it between its task's\n"
       "  steps (range and cross-parameter checks; non-commandable parameters are refused) and answers on\n"
       "  gondola/parameter_ack with the value now in force. Exit status: 0 accepted, 1 refused (with the\n"
       "  reason), 3 no answer within --timeout S (default 5).\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (gondola security init; default identity ground)\n"
       "  example: gondola param set modes max_accel_dps2 0.9 --domain 51",
       cmd_param},
      {"resume", "take a component of a running deployment out of fault or safe: `gondola resume az`",
       "usage: gondola resume COMPONENT... [--domain N] [--timeout S]\n"
       "  a component in fault (it reported one: a fatal event, see `gondola topic echo gondola/events`) or\n"
       "  safe writes only its declared safe outputs (a DAC at 0, a drive off) until resumed. This sends the\n"
       "  reserved name 'resume' on gondola/parameter_set; the owning task applies it between steps, resets\n"
       "  the component as at start (its own on_resume) and answers on gondola/parameter_ack with the state\n"
       "  now in force. A component that is running is refused with its state. Several COMPONENTs are sent\n"
       "  in turn (a restarted process's, all in safe). Exit status: 0 all accepted, 1 one refused (with\n"
       "  the reason), 3 one had no answer within --timeout S (default 5).\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (gondola security init; default identity ground)\n"
       "  example: gondola resume az --domain 51",
       cmd_resume},
      {"safe", "put a running component of a running deployment in safe: `gondola safe el`",
       "usage: gondola safe COMPONENT... [--domain N] [--timeout S]\n"
       "  from its next step the component writes only its declared safe outputs (a DAC at 0, a drive off,\n"
       "  brakes on) until `gondola resume COMPONENT`. Sent as the reserved name 'safe' on\n"
       "  gondola/parameter_set and answered on gondola/parameter_ack with the state now in force; refused\n"
       "  unless the component is running. Exit status: 0 accepted, 1 refused (with the reason), 3 no\n"
       "  answer within --timeout S (default 5).\n"
       "  --domain N  DDS domain (default: $GONDOLA_DOMAIN, else 0)\n"
       "  --security DIR [--identity NAME]  DDS Security (gondola security init; default identity ground)\n"
       "  example: gondola safe el --domain 51",
       cmd_safe},
      {"security", "DDS Security for a deployment: `gondola security init deploy/sim-distributed.xml --out sec`",
       "usage: gondola security init DEPLOY.xml --out DIR\n"
       "  makes DIR (new, or empty): a test CA (DIR/ca.pem, its key in DIR/private/), the governance\n"
       "  (DIR/governance.p7s: only authenticated participants join; commands and parameter sets encrypted\n"
       "  and signed, every other topic signed) and one identity per process and per ground role\n"
       "  (DIR/identities/NAME/: cert.pem, key.pem, permissions.p7s). Each process may publish exactly the\n"
       "  topics its bridge writes and read those it reads; only the identity 'ground' may write commands\n"
       "  and parameter sets; 'ground-readonly' reads everything and writes nothing. Then:\n"
       "    gondola launch DEPLOY.xml --security DIR        (or security=\"DIR\" on <deployment>)\n"
       "    gondola cmd ... --security DIR                  (identity ground; topic: ground-readonly)\n"
       "  Participants kept out are reported by every flight process as a 'participant_denied' event.\n"
       "  Keys and rotation: docs/security.md",
       cmd_security},
      {"sky", "sidereal time and az/el of a sky position or the sun: `gondola sky --lat -77.85 --lon 166.67 --utc 2015-01-02T00:00:00Z --sun`",
       "usage: gondola sky --lat DEG --lon DEG --utc ISO8601 (--radec RA_DEG DEC_DEG | --ra DEG --dec DEG | --sun)\n"
       "                   [--alt M] [--dut1 S]\n"
       "  prints one JSON line: utc, lat_deg, lon_deg, alt_m, lst_deg (local apparent sidereal time),\n"
       "  az_deg (from north through east) and el_deg of the ICRS position or of the sun.\n"
       "  --lat DEG     geodetic latitude, -90..90 (+ north)\n"
       "  --lon DEG     east longitude, -180..360\n"
       "  --utc TIME    UTC as 2015-01-02T00:00:00Z (fractional seconds allowed)\n"
       "  --alt M       height above the WGS84 ellipsoid (default 36000, float altitude)\n"
       "  --dut1 S      UT1-UTC from IERS Bulletin A, -0.9..0.9 (default 0)\n"
       "  No atmospheric refraction (negligible at float altitude); ERFA (IAU SOFA) astrometry.",
       cmd_sky},
      {"coverage", "the science scan's sky coverage over a period: HEALPix hit map, Mollweide figure, JSON",
       "usage: gondola coverage --out DIR [--lat DEG] [--lon DEG] [--alt M] [--start ISO8601] [--hours H] [--nside N]\n"
       "                        [--rate HZ] [--box RA1 DEC1 RA2 DEC2 RA3 DEC3 RA4 DEC4] [--track-ra DEG] [--el-every N]\n"
       "                        [--width PX] [--quiet]\n"
       "  drives the ObservingModes component in science scan (mode 3) with ideal pointing (az integrates\n"
       "  the requested rate, el is the requested elevation) and bins the boresight into a HEALPix map.\n"
       "  Writes DIR/coverage.fits (hits per pixel, RING, ICRS), DIR/coverage.png (Mollweide: log hits, box,\n"
       "  track point, hourly visible region, Galactic latitude lines) and DIR/coverage.json\n"
       "  (sky_fraction, hits_total, hours, sun_violations, el_range_deg, ...). Exit status 1 if the boresight\n"
       "  ever entered the sun's zone.\n"
       "  --lat, --lon   site (default McMurdo: -77.85, 166.67); --alt M (default 36000)\n"
       "  --start TIME   UTC start (default 2015-01-02T00:00:00Z); --hours H (default 24, up to 744)\n"
       "  --nside N      HEALPix N_side, a power of 2 up to 2048 (default 256)\n"
       "  --rate HZ      frame rate of the modes component, each frame a map sample (default 120)\n"
       "  --box ...      the science box's corners in order round it, ICRS deg (default: components/modes/README.md)\n"
       "  --track-ra DEG the track point's RA; --el-every N: elevation follows it every n-th turn-around\n"
       "  --width PX     width of the figure's map (default 1600; its height is half)",
       cmd_coverage},
      {"soak", "the deployment across two hosts (network namespaces), faults injected while it scans",
       "usage: gondola soak DEPLOY.xml --faults FILE [--duration S] [--out DIR] [--domain N] [--scenario NAME] [--quiet]\n"
       "       gondola soak analyse DIR\n"
       "  runs DEPLOY.xml on real time across two hosts made of network namespaces joined by a veth (its\n"
       "  first host alone, the others beside the ground), with the scan of --scenario (default\n"
       "  sine-scan-short), and injects the faults of FILE (deploy/faults/: kill, stop, link_down,\n"
       "  packet_loss, rogue). As the ground, it resumes a restarted process's components and commands the\n"
       "  scan again. For every fault: time to each safe state it must trigger, time each side saw a process\n"
       "  lost, time to recovery and to an az rate error back under 0.02 deg/s RMS; and the gates (no\n"
       "  process died unless killed, no reliable sample lost and no warning outside the faults' windows,\n"
       "  resident memory growth < 5 %). Writes DIR/report.json (default DIR: soak-out) and prints the\n"
       "  table; exit status 1 if a gate failed. Needs root. docs/soak.md.\n"
       "  analyse DIR   the analysis of a soak's output again (DIR/report.json rewritten, the table printed)\n"
       "  --duration S  wall seconds (default 300)\n"
       "  --domain N    DDS domain (default 218); the namespaces are named after it",
       cmd_soak},
      {"ground", "the ground station: a live dashboard in the browser, alarms, commanding with a token",
       "usage: gondola ground [--domain N] [--listen ADDR:PORT] [--record DIR] [--limits FILE] [--deployment FILE]\n"
       "                      [--token-file FILE | --read-only] [--command-log FILE] [--web-root DIR] [--seconds S]\n"
       "  reads the domain's telemetry (tlm/*) and health topics (heartbeats, task timing, DDS links,\n"
       "  events, acknowledgements) and serves the dashboard at http://ADDR:PORT/ (default\n"
       "  127.0.0.1:8080, loopback only; --listen 0.0.0.0:8080 opens it to the ground network). A value\n"
       "  older than its topic's rhythm is shown stale, a process without heartbeats for 1 s lost.\n"
       "  Commanding from the page needs the token printed at start (the page's address ?token=T), or\n"
       "  written to --token-file FILE (mode 0600); --read-only: no token, every command refused.\n"
       "  --limits FILE      yellow/red limits per channel (deploy/limits.xml); crossings raise alarms\n"
       "                     that latch until acknowledged\n"
       "  --deployment FILE  the deployment running: its components' own checks vet parameter sets and\n"
       "                     fill the forms' ranges; the ground keeps off its real-time tasks' CPUs\n"
       "  --record DIR       the archive as `gondola record` writes it (getdata dirfile, kst2 plots it live),\n"
       "                     with the command log (DIR/commands.log)\n"
       "  --command-log FILE every command (who, what, when, answer), one JSON object a line\n"
       "  --seconds S        stop after S seconds (default: until Ctrl-C). ground/README.md",
       cmd_ground},
      {"sweep", "a scenario on simulated time for every combination of parameter values: table and figure",
       "usage: gondola sweep SCENARIO --param COMPONENT.PARAMETER=V1,V2,... [--param ...] [--deployment FILE]\n"
       "                     [--duration S] [--jobs N] [--out DIR]\n"
       "  runs SCENARIO (a name of sim/scenarios/ or a file) once per combination of the values (each\n"
       "  --param an axis; e.g. plant.gondola_inertia_kgm2=3000,5000,7000), each case its own\n"
       "  `gondola run` process, --jobs at a time (default: one per CPU). Every case is checked before\n"
       "  the first runs. Writes DIR/case-NN/ (scenario.xml, report.json, figures, run.log) and\n"
       "  DIR/sweep.md, .csv, .json: per case the az rate error (scored scan frames and whole scan\n"
       "  periods), the pointing solution's error against truth (az RMS and max, el RMS), the yaw gyro\n"
       "  bias estimated and true, and which bar (0.02 deg/s, 1 arcmin) it misses; DIR/sweep.png plots\n"
       "  both errors per case. Exit status 1 if a case did not run to its end.\n"
       "  --deployment FILE  default deploy/sim.xml; --out DIR default sweep-out; --duration S overrides\n"
       "  the scenario's. docs/pointing.md.",
       cmd_sweep},
      {"preview", "operator previews: `gondola preview scan|elevation --out DIR`",
       "usage: gondola preview scan|elevation [options]\n"
       "  elevation [--from DEG] [--to DEG] [--step DEG] --out DIR\n"
       "      the elevation drive's geometry over the stroke (default 11.6..56.4 deg, step 0.05):\n"
       "      DIR/elevation.csv (el_deg, length_mm, dl_dtheta_mm_per_deg, pulse_hz_per_dps, rate_max_dps)\n"
       "      and DIR/elevation.png (pulse frequency per deg/s, dl/dtheta and omega_max against elevation)\n"
       "  scan [--center DEG] [--amplitude DEG] [--accel DPS2] [--overshoot DEG] [--min-rate DPS] [--el DEG]\n"
       "       [--step DEG] --out DIR\n"
       "      the sine scan's requested az rate against az for both directions (defaults: centre 0, A 45,\n"
       "      accel 0.8, overshoot 0.15, min rate 0.05, step 0.01), computed by the ObservingModes component:\n"
       "      DIR/profile.csv (az_deg, direction, rate_req_dps, accel_req_dps2, region) and DIR/profile.png",
       cmd_preview},
  };
  return list;
}

}  // namespace gondola::app
