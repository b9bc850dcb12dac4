#pragma once
// `gondola ground`: the feed, the model of what the ground knows, the dashboard's server and the
// command desk in one process, beside the flight processes (never in their way: it only reads
// telemetry taps and health topics, and its own threads do all its work).
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/deployment.hpp"
#include "runtime/dds/domain.hpp"
#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::ground {

struct StationOptions {
  dds::Domain domain;
  std::string listen = "127.0.0.1:8080";  // civetweb's listening_ports: "ADDR:PORT"
  std::string web_root;                   // the built page (ground/web)
  std::string limits_file;                // empty: no limits
  std::string command_log;                // empty: the log is kept in memory only
  std::optional<DeploymentSpec> deployment;
  std::string token;                      // empty: read-only, every command refused with 403
  // Every sample, as the feed delivered it (the archive's recorder), on the feed's thread.
  std::function<void(const dds::FlatSample&)> on_sample;
  // Every line of the command log (who, what, when, answer) as it is written.
  std::function<void(const nlohmann::json&)> on_command;
};

class Station {
 public:
  // Throws std::runtime_error naming what failed (the limits file, the port in use, the web root).
  explicit Station(StationOptions options);
  ~Station();
  Station(const Station&) = delete;
  Station& operator=(const Station&) = delete;

  // One line for the operator's terminal: topics, samples, clients, alarms.
  std::string progress_line() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gondola::ground
