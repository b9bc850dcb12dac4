#include "soak/rogue.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gondola/msg/modes.h>
#include "runtime/hash_mix.hpp"

namespace gondola::soak {
namespace {

struct RogueCommand {
  std::string text;       // what is sent, for the report
  std::string component;  // who must answer
  bool good;              // true: valid, to the value in force, must be accepted
  std::function<dds::CommandOutcome(dds::Commander&)> send;
};

msg::ModeCommand mode_command(uint8_t mode, double az, double el, double center, double amplitude, double accel) {
  msg::ModeCommand c;
  c.mode(mode);
  c.az_deg(az);
  c.el_deg(el);
  c.center_az_deg(center);
  c.amplitude_deg(amplitude);
  c.accel_dps2(accel);
  return c;
}

std::vector<RogueCommand> rogue_list() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<RogueCommand> list;
  const auto mode = [&](std::string text, msg::ModeCommand c) {
    list.push_back({std::move(text), "modes", false,
                    [c](dds::Commander& g) { return g.send("modes", "command", c, 2.0); }});
  };
  mode("mode 9 (no such mode)", mode_command(9, 0, 40, 0, 0, 0));
  mode("goto az NaN", mode_command(1, nan, 40, 0, 0, 0));
  mode("goto el +inf", mode_command(1, 100, inf, 0, 0, 0));
  mode("goto el -inf", mode_command(1, 100, -inf, 0, 0, 0));
  mode("sine_scan centre NaN", mode_command(2, 0, 40, nan, 45, 0.8));
  mode("sine_scan amplitude 1e308", mode_command(2, 0, 40, 196, 1e308, 0.8));
  mode("sine_scan accel -1", mode_command(2, 0, 40, 196, 45, -1));
  mode("sine_scan accel NaN", mode_command(2, 0, 40, 196, 45, nan));
  mode("sine_scan el NaN", mode_command(2, 0, nan, 196, 45, 0.8));
  const auto param = [&](std::string component, std::string name, std::string value, bool good) {
    list.push_back({"param " + component + " " + name + " '" + value + "'", component, good,
                    [=](dds::Commander& g) { return g.set_parameter(component, name, value, 2.0); }});
  };
  param("az", "gyro_stale_ms", "nan", false);
  param("az", "gyro_stale_ms", "inf", false);
  param("az", "gyro_stale_ms", "1e309", false);
  param("az", "gyro_stale_ms", "-5", false);
  param("az", "gyro_stale_ms", "two", false);
  param("az", "gyro_stale_ms", "", false);
  param("az", "g_p", "1e300", false);
  param("az", "dac_limit_counts", "4294967297", false);
  param("az", "no_such_parameter", "1", false);
  param("pivot", "g_3", "-1e300", false);
  param("pivot", "dac_full_scale_v", "3", false);  // deployment only: never commandable
  param("modes", "latency_frames", "-inf", false);
  param("modes", "overshoot_deg", "0x10", false);
  param("el", "no_such_parameter", "nan", false);
  // Sets to the values in force: the scan goes on unchanged, each must be accepted.
  param("az", "gyro_stale_ms", "2", true);
  param("modes", "latency_frames", "2.75", true);
  param("pivot", "rw_state_stale_ms", "50", true);
  return list;
}

}  // namespace

nlohmann::json send_rogue_commands(dds::Commander& ground, const DeploymentSpec& spec, int count, uint64_t seed) {
  std::vector<RogueCommand> list;
  for (auto& c : rogue_list())
    if (spec.find_component(c.component)) list.push_back(std::move(c));
  nlohmann::json r = {{"sent", 0}, {"bad_refused", 0}, {"bad_accepted", 0}, {"bad_unanswered", 0},
                      {"good_accepted", 0}, {"good_refused", 0}, {"accepted_bad", nlohmann::json::array()},
                      {"refusals", nlohmann::json::object()}};
  if (list.empty()) return r;
  for (int i = 0; i < count; ++i) {
    // Every command of the list once before any twice, then at random.
    const RogueCommand& c = list[i < static_cast<int>(list.size()) ? i : hash_mix(seed + i) % list.size()];
    const dds::CommandOutcome o = c.send(ground);
    r["sent"] = r["sent"].get<int>() + 1;
    const auto bump = [&](const char* k) { r[k] = r[k].get<int>() + 1; };
    using S = dds::CommandOutcome::Status;
    if (c.good) {
      bump(o.status == S::accepted ? "good_accepted" : "good_refused");
      if (o.status != S::accepted) r["refusals"][c.text] = o.reason;
    } else if (o.status == S::accepted) {
      bump("bad_accepted");
      r["accepted_bad"].push_back(c.text);
    } else {
      bump(o.status == S::refused ? "bad_refused" : "bad_unanswered");
      if (r["refusals"].size() < 40) r["refusals"][c.text] = o.reason;
    }
  }
  return r;
}

}  // namespace gondola::soak
