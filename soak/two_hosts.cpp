#include "soak/two_hosts.hpp"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gondola::soak {

void run_checked(const std::string& command) {
  const std::string full = command + " 2>&1";
  std::FILE* p = popen(full.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + command);
  std::string output;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) output += buf.data();
  const int status = pclose(p);
  if (status != 0) throw std::runtime_error("`" + command + "` failed: " + output);
}

namespace {
void run_quietly(const std::string& command) {
  const std::string full = command + " > /dev/null 2>&1";
  if (std::system(full.c_str()) != 0) { /* nothing to remove */ }
}
}  // namespace

TwoHosts::TwoHosts(int tag) {
  const std::string t = std::to_string(tag);
  netns_[0] = "gsoak" + t + "a";
  netns_[1] = "gsoak" + t + "b";
  veth_[0] = "gsk" + t + "a";
  veth_[1] = "gsk" + t + "b";
  for (const auto& n : netns_) run_quietly("ip netns del " + n);
  const std::string net = "10.79." + std::to_string(tag % 256) + ".";
  run_checked("ip netns add " + netns_[0]);
  run_checked("ip netns add " + netns_[1]);
  run_checked("ip link add " + veth_[0] + " type veth peer name " + veth_[1]);
  for (int s = 0; s < 2; ++s) {
    run_checked("ip link set " + veth_[s] + " netns " + netns_[s]);
    run_checked("ip -n " + netns_[s] + " addr add " + net + std::to_string(s + 1) + "/24 dev " + veth_[s]);
    run_checked("ip -n " + netns_[s] + " link set lo up");
    run_checked("ip -n " + netns_[s] + " link set " + veth_[s] + " up multicast on");
    run_checked("ip -n " + netns_[s] + " route add 224.0.0.0/4 dev " + veth_[s]);  // DDS discovery is multicast
  }
}

TwoHosts::~TwoHosts() {
  for (const auto& n : netns_) run_quietly("ip netns del " + n);
}

std::vector<std::string> TwoHosts::on_host(int side, const std::string& hostname, const std::vector<std::string>& argv,
                                           const std::string& cpus) const {
  std::string line = "hostname " + hostname + " && exec";
  if (!cpus.empty()) line += " taskset -c " + cpus;
  for (const auto& a : argv) line += " '" + a + "'";
  return {"/usr/sbin/ip", "netns", "exec", netns_[side], "unshare", "-u", "sh", "-c", line};
}

void TwoHosts::enter(int side) const {
  const std::string path = "/run/netns/" + netns_[side];
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  const int rc = setns(fd, CLONE_NEWNET);
  close(fd);
  if (rc != 0) throw std::runtime_error("cannot enter " + netns_[side] + ": " + std::strerror(errno));
}

void TwoHosts::set_link(bool up) {
  run_checked("ip -n " + netns_[0] + " link set " + veth_[0] + (up ? " up" : " down"));
}

void TwoHosts::set_loss(double percent) {
  // On each side, packets coming in from the veth are dropped at random: both directions lose.
  for (int s = 0; s < 2; ++s) {
    const std::string nft = "ip netns exec " + netns_[s] + " nft ";
    if (loss_percent_ > 0) run_checked(nft + "delete table inet gondola_soak");
    if (percent > 0) {
      char rule[256];
      std::snprintf(rule, sizeof rule,
                    "'add table inet gondola_soak; add chain inet gondola_soak in { type filter hook input priority 0; }; "
                    "add rule inet gondola_soak in iifname %s numgen random mod 100 < %d drop'",
                    veth_[s].c_str(), static_cast<int>(percent + 0.5));
      run_checked(std::string("echo ") + rule + " | " + nft + "-f -");
    }
  }
  loss_percent_ = percent;
}

}  // namespace gondola::soak
