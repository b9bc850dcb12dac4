#pragma once
// Two hosts on one machine: network namespaces joined by a veth pair, each reached with
// `ip netns exec`, and the faults of the link between them (down, random loss with nftables).
// Needs root. The namespaces are removed when this object goes, and any left by a soak that was
// killed are removed before they are made again.
#include <string>
#include <vector>

namespace gondola::soak {

class TwoHosts {
 public:
  // Names derive from `tag` (the soak's DDS domain), so soaks on different domains never meet.
  explicit TwoHosts(int tag);
  ~TwoHosts();
  TwoHosts(const TwoHosts&) = delete;
  TwoHosts& operator=(const TwoHosts&) = delete;

  const std::string& netns(int side) const { return netns_[side]; }
  // argv that runs `argv` on host `side` with `hostname` as its host name (its own UTS namespace),
  // kept to the CPUs `cpus` (taskset's list, e.g. "0") unless empty.
  std::vector<std::string> on_host(int side, const std::string& hostname, const std::vector<std::string>& argv,
                                   const std::string& cpus = "") const;
  // Moves the calling thread (and the threads it starts afterwards) onto host `side`.
  void enter(int side) const;

  void set_link(bool up);
  void set_loss(double percent);  // 0: none
  double loss_percent() const { return loss_percent_; }

 private:
  std::string netns_[2], veth_[2];
  double loss_percent_ = 0;
};

// Runs a shell command; throws std::runtime_error with the command and its output if it fails.
void run_checked(const std::string& command);

}  // namespace gondola::soak
