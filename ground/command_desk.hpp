#pragma once
// The dashboard's commanding: the forms a deployment's commands need (from the components' own
// declarations), a command from the page read and checked, sent over DDS and answered with the
// component's acknowledgement, and the command log (who, what, when, answer).
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/component.hpp"
#include "runtime/deployment.hpp"
#include "runtime/dds/domain.hpp"
#include "runtime/dds/tools.hpp"

namespace gondola::ground {

// A command body the ground cannot read (HTTP 400): names the member and what would be right.
class BadCommand : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandDesk {
 public:
  // `deployment` (optional) names the components: parameter sets are then checked by a copy of
  // the component itself before they are sent (its own ranges and reasons, not a second table).
  // `log_path` (optional): the command log, one JSON object a line; `also_log` (optional) hears
  // every entry too (the archive's commands.log).
  using LogSink = std::function<void(const nlohmann::json& entry)>;
  CommandDesk(const dds::Domain& domain, const std::optional<DeploymentSpec>& deployment, const std::string& log_path,
              LogSink also_log = {});
  ~CommandDesk();

  // hello.commands (ground/README.md).
  nlohmann::json forms() const;
  // Sends `body` and waits for its answer: {"status","reason","command_id","value"}. Throws
  // BadCommand before anything is sent if the body is malformed.
  nlohmann::json execute(const nlohmann::json& body, const std::string& who);
  // The log's entries since the previous call (the server forwards them to the page).
  std::vector<nlohmann::json> take_log();

 private:
  nlohmann::json send(const nlohmann::json& body);
  nlohmann::json check_parameter(const nlohmann::json& body);
  void log(const nlohmann::json& entry);

  std::mutex mutex_;  // one command at a time: each waits for its own acknowledgement
  std::unique_ptr<dds::Commander> commander_;
  std::map<std::string, std::unique_ptr<Component>> components_;
  std::string modes_, pivot_, elevation_;  // the command targets' component names  // name -> a copy, for checks and forms
  std::FILE* log_file_ = nullptr;
  LogSink also_log_;
  std::mutex log_mutex_;  // the log's own: the page's updates never wait for an acknowledgement
  std::vector<nlohmann::json> new_entries_;
};

}  // namespace gondola::ground
