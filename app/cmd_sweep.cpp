// gondola sweep: one scenario run on simulated time for every combination of plant (or any
// component's) parameter values, each case its own `gondola run` process (up to --jobs at once),
// then a table (markdown, CSV, JSON) and a figure of the rate and pointing errors per case.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "report/plot.hpp"
#include "runtime/process/child_process.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "runtime/xml_reader.hpp"
#include "sim/closed_loop/scenario_file.hpp"

extern char** environ;

namespace gondola::app {
namespace {

namespace fs = std::filesystem;

// The bars the issue of record and the paper set (README.md, docs/pointing.md).
constexpr double kRateBarDps = 0.02;
constexpr double kPointingBarArcmin = 1.0;

struct Axis {
  std::string component, name;
  std::vector<std::string> values;
  std::string label() const { return component + "." + name; }
};

struct Case {
  int index = 0;
  std::vector<std::string> values;  // one per axis
  fs::path dir;
  pid_t pid = -1;
  int status = -1;
  double wall_s = 0.0;
  nlohmann::json report;
};

// "plant.gondola_inertia_kgm2=3000,5000,7000"
Axis parse_axis(const std::string& text) {
  const auto eq = text.find('='), dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
    throw cli::UsageError("--param " + text + ": expected COMPONENT.PARAMETER=V1,V2,... e.g. "
                          "plant.gondola_inertia_kgm2=3000,5000,7000");
  Axis a{text.substr(0, dot), text.substr(dot + 1, eq - dot - 1), {}};
  std::stringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');) {
    if (v.empty()) throw cli::UsageError("--param " + text + ": an empty value (two commas, or one at an end)");
    a.values.push_back(v);
  }
  if (a.values.empty()) throw cli::UsageError("--param " + text + ": no values after '='");
  return a;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// The scenario's text with the case's values set before start, right after its opening tag.
std::string case_scenario(const std::string& base, const std::vector<Axis>& axes, const std::vector<std::string>& values) {
  const auto open = base.find("<scenario");
  const auto end = open == std::string::npos ? std::string::npos : base.find('>', open);
  if (end == std::string::npos) throw std::runtime_error("the scenario has no <scenario> element");
  std::string params = "\n  <!-- gondola sweep: this case's values -->";
  for (size_t i = 0; i < axes.size(); ++i)
    params += "\n  <param component=\"" + xml_escape(axes[i].component) + "\" name=\"" + xml_escape(axes[i].name) +
              "\" value=\"" + xml_escape(values[i]) + "\"/>";
  return base.substr(0, end + 1) + params + base.substr(end + 1);
}

pid_t spawn_run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int e = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (e != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(e));
  return pid;
}

double number_at(const nlohmann::json& j, const std::vector<std::string>& path) {
  const nlohmann::json* at = &j;
  for (const auto& key : path) {
    if (!at->is_object() || !at->contains(key)) return NAN;
    at = &(*at)[key];
  }
  return at->is_number() ? at->get<double>() : NAN;
}

struct Row {
  double rate_err_dps, rate_err_whole_dps, pointing_az_arcmin, pointing_az_max_arcmin, pointing_el_arcmin;
  double bias_est_dph, bias_true_dph;
  double rw_max_dps, rw_voltage_limited_s;  // why a case misses the rate bar, usually
};

Row row_of(const nlohmann::json& r) {
  return {number_at(r, {"az", "rate_err_rms_dps"}),
          number_at(r, {"az", "rate_err_rms_whole_periods_dps"}),
          number_at(r, {"pointing", "az_err_rms_arcmin"}),
          number_at(r, {"pointing", "az_err_max_arcmin"}),
          number_at(r, {"pointing", "el_err_rms_arcmin"}),
          number_at(r, {"pointing", "gyro_bias_yaw_estimate_dph"}),
          number_at(r, {"pointing", "gyro_bias_yaw_true_dph"}),
          number_at(r, {"rw", "speed_max_abs_dps"}),
          number_at(r, {"components", "plant", "rw_voltage_limited_ticks"}) /
              number_at(r, {"tasks", "fast", "rate_hz"})};
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string verdict(const Row& r) {
  std::string why;
  if (!(r.rate_err_dps < kRateBarDps)) {
    why += "rate error above 0.02 deg/s";
    if (r.rw_voltage_limited_s > 0)
      why += " (the wheel at its voltage limit for " + fmt("%.0f", r.rw_voltage_limited_s) + " s)";
  }
  if (!(r.pointing_az_arcmin < kPointingBarArcmin))
    why += std::string(why.empty() ? "" : "; ") + "pointing error above 1 arcmin";
  return why.empty() ? "meets both bars" : why;
}

// Writes DIR/sweep.md, .csv, .json and .png; returns the markdown table.
std::string write_outputs(const fs::path& out, const std::string& scenario, const std::vector<Axis>& axes,
                          const std::vector<Case>& cases) {
  std::ostringstream md;
  std::ofstream csv(out / "sweep.csv");
  md << "Sweep of `" << scenario << "` (gondola sweep; bars: az rate error < 0.02 deg/s RMS over the scored scan "
     << "frames, pointing error of the solution < 1 arcmin RMS).\n\n| case |";
  csv << "case";
  for (const auto& a : axes) {
    md << " " << a.label() << " |";
    csv << "," << a.label();
  }
  md << " rate err [deg/s] | rate err, whole periods [deg/s] | RW max [deg/s] | pointing az RMS [arcmin] | "
        "az max [arcmin] | el RMS [arcmin] | bias est / true [deg/h] | verdict |\n|---|";
  csv << ",rate_err_rms_dps,rate_err_rms_whole_periods_dps,pointing_az_err_rms_arcmin,pointing_az_err_max_arcmin,"
         "pointing_el_err_rms_arcmin,gyro_bias_yaw_estimate_dph,gyro_bias_yaw_true_dph,rw_speed_max_abs_dps,"
         "rw_voltage_limited_s,exit\n";
  for (size_t i = 0; i < axes.size(); ++i) md << "---|";
  md << "---|---|---|---|---|---|---|---|\n";
  nlohmann::json j = nlohmann::json::array();
  for (const Case& c : cases) {
    const Row r = row_of(c.report);
    md << "| " << c.index << " |";
    csv << c.index;
    nlohmann::json jc = {{"case", c.index}, {"dir", c.dir.string()}, {"exit", process::exit_text(c.status)}};
    for (size_t i = 0; i < axes.size(); ++i) {
      md << " " << c.values[i] << " |";
      csv << "," << c.values[i];
      jc["values"][axes[i].label()] = c.values[i];
    }
    const bool ran = WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
    md << " " << fmt("%.4f", r.rate_err_dps) << " | " << fmt("%.4f", r.rate_err_whole_dps) << " | "
       << fmt("%.0f", r.rw_max_dps) << " | " << fmt("%.3f", r.pointing_az_arcmin) << " | " << fmt("%.3f", r.pointing_az_max_arcmin) << " | "
       << fmt("%.3f", r.pointing_el_arcmin) << " | " << fmt("%.2f", r.bias_est_dph) << " / "
       << fmt("%.2f", r.bias_true_dph) << " | "
       << (ran ? verdict(r) : "did not run: " + process::exit_text(c.status) + ", see " + (c.dir / "run.log").string())
       << " |\n";
    csv << "," << r.rate_err_dps << "," << r.rate_err_whole_dps << "," << r.pointing_az_arcmin << ","
        << r.pointing_az_max_arcmin << "," << r.pointing_el_arcmin << "," << r.bias_est_dph << "," << r.bias_true_dph
        << "," << r.rw_max_dps << "," << r.rw_voltage_limited_s << "," << process::exit_text(c.status) << "\n";
    jc["rate_err_rms_dps"] = r.rate_err_dps;
    jc["rate_err_rms_whole_periods_dps"] = r.rate_err_whole_dps;
    jc["pointing_az_err_rms_arcmin"] = r.pointing_az_arcmin;
    jc["pointing_az_err_max_arcmin"] = r.pointing_az_max_arcmin;
    jc["rw_speed_max_abs_dps"] = r.rw_max_dps;
    jc["rw_voltage_limited_s"] = r.rw_voltage_limited_s;
    jc["verdict"] = ran ? verdict(r) : "did not run";
    j.push_back(jc);
  }
  std::ofstream(out / "sweep.json") << j.dump(2) << "\n";

  plot::Figure fig(2, 1, "gondola sweep: " + scenario, 1200, 760);
  std::vector<double> x, rate, whole, point, point_max;
  for (const Case& c : cases) {
    const Row r = row_of(c.report);
    x.push_back(c.index);
    rate.push_back(r.rate_err_dps);
    whole.push_back(r.rate_err_whole_dps);
    point.push_back(r.pointing_az_arcmin);
    point_max.push_back(r.pointing_az_max_arcmin);
  }
  auto& top = fig.axes(0, 0);
  top.title = "az rate error per case (sweep.md lists each case's values)";
  top.xlabel = "case";
  top.ylabel = "deg/s RMS (log)";
  top.log_y = true;  // a case that meets the bar and one that lost the scan differ by 100x
  top.points("scored scan frames", x, rate);
  top.points("whole scan periods", x, whole);
  top.hline(kRateBarDps, "bar 0.02 deg/s", plot::Color::red());
  auto& bottom = fig.axes(1, 0);
  bottom.title = "pointing solution minus truth, azimuth";
  bottom.xlabel = "case";
  bottom.ylabel = "arcmin";
  bottom.points("RMS", x, point);
  bottom.points("max", x, point_max);
  bottom.hline(kPointingBarArcmin, "bar 1 arcmin RMS", plot::Color::red());
  fig.save_png((out / "sweep.png").string());
  std::ofstream(out / "sweep.md") << md.str();
  return md.str();
}

}  // namespace

int cmd_sweep(const std::vector<std::string>& argv_in) {
  // --param may be given once per axis: taken out here, the rest parsed as usual.
  std::vector<Axis> axes;
  std::vector<std::string> argv;
  for (size_t i = 0; i < argv_in.size(); ++i) {
    if (argv_in[i] == "--param") {
      if (i + 1 >= argv_in.size()) throw cli::UsageError("--param needs COMPONENT.PARAMETER=V1,V2,...");
      axes.push_back(parse_axis(argv_in[++i]));
    } else {
      argv.push_back(argv_in[i]);
    }
  }
  cli::Args args(argv, {}, {"--deployment", "--duration", "--jobs", "--out"});
  if (args.positional().size() != 1) throw cli::UsageError("expected one scenario, e.g. gondola sweep sine-scan --param ...");
  if (axes.empty()) throw cli::UsageError("expected at least one --param COMPONENT.PARAMETER=V1,V2,...");
  const std::string deployment = args.get_or("--deployment", "deploy/sim.xml");
  const long jobs = args.integer_in("--jobs", std::max(1L, static_cast<long>(sysconf(_SC_NPROCESSORS_ONLN))), 1, 64);
  const std::string duration = args.get("--duration") ? fmt("%.17g", args.number_in("--duration", 0, 1e-3, 1e7)) : "";
  const fs::path out = args.get_or("--out", "sweep-out");

  // Everything is checked before the first case runs: the deployment, the scenario, every value.
  const DeploymentSpec spec = process::load_checked_deployment(deployment, all_components());
  const std::string scenario_path = closed_loop::resolve_scenario(args.positional()[0], deployment);
  const closed_loop::Scenario base = closed_loop::load_scenario(scenario_path);
  for (const auto& a : axes)
    for (const auto& p : base.params)
      if (!p.at_s && p.component == a.component && p.name == a.name)
        throw cli::UsageError("--param " + a.label() + ": " + p.where.str() + " sets it already; sweep a parameter " +
                              "the scenario leaves alone, or a copy of the scenario without that line");
  const std::string base_text = read_text_file(scenario_path, "scenario");

  std::vector<Case> cases(1);
  for (const auto& a : axes) {
    std::vector<Case> grown;
    for (const Case& c : cases)
      for (const auto& v : a.values) {
        Case n = c;
        n.values.push_back(v);
        grown.push_back(n);
      }
    cases = grown;
  }
  // Every case is checked with its own values before anything is written or run (a value out of
  // range, say): a sweep that cannot run leaves nothing behind.
  std::vector<std::string> texts;
  for (size_t i = 0; i < cases.size(); ++i) {
    Case& c = cases[i];
    c.index = static_cast<int>(i + 1);
    char name[32];
    std::snprintf(name, sizeof name, "case-%02d", c.index);
    c.dir = out / name;
    texts.push_back(case_scenario(base_text, axes, c.values));
    try {
      closed_loop::check_scenario(closed_loop::parse_scenario(texts.back(), (c.dir / "scenario.xml").string()), spec,
                                  all_components());
    } catch (const DeploymentError& e) {
      std::string values;
      for (size_t a = 0; a < axes.size(); ++a) values += (a ? " " : "") + axes[a].label() + "=" + c.values[a];
      throw cli::UsageError(std::string(name) + " (" + values + ") cannot run, nothing was started: " + e.what());
    }
  }
  cli::make_output_dir("--out", out.string());
  for (size_t i = 0; i < cases.size(); ++i) {
    fs::create_directories(cases[i].dir);
    std::ofstream(cases[i].dir / "scenario.xml") << texts[i];
  }

  std::fprintf(stderr, "sweep: %zu cases of %s on %s, %ld at a time, into %s\n", cases.size(), scenario_path.c_str(),
               deployment.c_str(), jobs, out.c_str());
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::map<pid_t, Case*> running;
  std::map<pid_t, std::chrono::steady_clock::time_point> started;
  size_t next = 0, done = 0;
  while (done < cases.size()) {
    while (next < cases.size() && running.size() < static_cast<size_t>(jobs)) {
      Case& c = cases[next++];
      std::vector<std::string> run = {self, "run", deployment, "--scenario", (c.dir / "scenario.xml").string(),
                                      "--out", c.dir.string(), "--quiet"};
      if (!duration.empty()) run.insert(run.end(), {"--duration", duration});
      c.pid = spawn_run(run, c.dir / "run.log");
      running[c.pid] = &c;
      started[c.pid] = std::chrono::steady_clock::now();
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Case& c = *it->second;
    running.erase(it);
    c.status = status;
    c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started[pid]).count();
    ++done;
    std::ifstream report(c.dir / "report.json");
    if (report) c.report = nlohmann::json::parse(report, nullptr, false);
    const Row r = row_of(c.report);
    std::string values;
    for (size_t i = 0; i < axes.size(); ++i) values += (i ? " " : "") + axes[i].label() + "=" + c.values[i];
    std::fprintf(stderr, "  case %d (%zu/%zu) %s: %s, rate err %s deg/s, pointing %s arcmin RMS, %.0f s\n", c.index,
                 done, cases.size(), values.c_str(), process::exit_text(status).c_str(),
                 fmt("%.4f", r.rate_err_dps).c_str(), fmt("%.3f", r.pointing_az_arcmin).c_str(), c.wall_s);
  }
  std::printf("%s", write_outputs(out, args.positional()[0], axes, cases).c_str());
  std::fprintf(stderr, "sweep: table %s/sweep.md (and .csv, .json), figure %s/sweep.png\n", out.c_str(), out.c_str());
  for (const Case& c : cases)
    if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) return 1;
  return 0;
}

}  // namespace gondola::app
