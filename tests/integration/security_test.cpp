// DDS Security as the operators use it: `gondola security init` for deploy/sim-distributed.xml,
// `gondola launch --security` (three processes, real time, DDS domain 209), and on the ground:
//   - the commanding identity's scan command is accepted and runs;
//   - the read-only identity sees the telemetry, and cannot command (its middleware refuses);
//     its holder granting itself commands with a CA of its own is refused and reported;
//   - a participant without identity (gondola cmd without --security, and a Cyclone DDS peer)
//     is not delivered anything: the mode does not change, and the flight side reports it;
//   - a packet capture on loopback holds the telemetry in the clear (signed only) but not the
//     command's bytes, which an unsecured run (domain 210) shows in the clear.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/command_line.hpp"

namespace {

namespace fs = std::filesystem;
using gondola::testing::BackgroundCommand;
using gondola::testing::run_command;
using ::testing::HasSubstr;

const std::string kBin = GONDOLA_BIN;
const std::string kDeploy = std::string(GONDOLA_SOURCE_DIR) + "/deploy/sim-distributed.xml";

// The sine scan the ground commands: values no telemetry repeats in this order (centre,
// amplitude, then acceleration, as ModeCommand holds them).
constexpr double kCenter = 211.123456, kAmplitude = 33.3, kAccel = 0.7654321;
const std::string kScan =
    " cmd mode sine_scan --center 211.123456 --amplitude 33.3 --accel 0.7654321 --el 40 --to modes";

std::string command_bytes() {
  std::string b(24, '\0');
  std::memcpy(&b[0], &kCenter, 8);  // CDR little endian, as the x86 host
  std::memcpy(&b[8], &kAmplitude, 8);
  std::memcpy(&b[16], &kAccel, 8);
  return b;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// tcpdump on loopback into `file` while it lives (needs CAP_NET_RAW: the tests run as root).
class Capture {
 public:
  explicit Capture(const fs::path& file) : file_(file) {
    const fs::path log = file.string() + ".log";
    const auto r = run_command("tcpdump -i lo -U -n -w " + file.string() + " udp 2>" + log.string() +
                               " >/dev/null & echo $!");
    pid_ = std::atoi(r.out.c_str());
    for (int i = 0; i < 100 && read_all(log).find("listening on") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    listening_ = read_all(log).find("listening on") != std::string::npos;
    if (!listening_) error_ = read_all(log);
  }
  // Stops tcpdump (it writes what it holds) and returns the capture's bytes.
  std::string finish() {
    if (pid_ > 0) {
      ::kill(pid_, SIGINT);
      for (int i = 0; i < 100 && ::kill(pid_, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      pid_ = -1;
    }
    return read_all(file_);
  }
  ~Capture() { finish(); }
  bool listening() const { return listening_; }
  const std::string& error() const { return error_; }

 private:
  fs::path file_;
  int pid_ = -1;
  bool listening_ = false;
  std::string error_;
};

nlohmann::json mode_status(const std::string& tool_options) {
  const auto r = run_command(kBin + " topic echo tlm/modes/status --count 1 --seconds 10" + tool_options);
  if (r.status != 0) return {{"error", r.out}};
  return nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
}

// The read-only identity's key with permissions that let it command, signed by a CA of the
// holder's own (and the governance re-signed by it, as its middleware needs): what an insider
// with the read-only key could try. Returns rogue_commander's arguments after DOMAIN.
std::string forge_commanding_permissions(const fs::path& keys, const fs::path& rogue) {
  fs::create_directories(rogue);
  const std::string ca = (rogue / "ca.pem").string(), ca_key = (rogue / "ca.key").string();
  const auto sign = [&](const fs::path& in, const fs::path& out) {
    return run_command("openssl smime -sign -text -in " + in.string() + " -out " + out.string() + " -signer " + ca +
                       " -inkey " + ca_key);
  };
  const fs::path id = keys / "identities" / "ground-readonly";
  std::string permissions = read_all(id / "permissions.xml");
  permissions.replace(permissions.find("        <subscribe>"), 0,
                      "        <publish><topics><topic>cmd/*</topic></topics></publish>\n");
  std::ofstream(rogue / "permissions.xml") << permissions;
  for (const auto& r : {run_command("openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out " + ca_key),
                        run_command("openssl req -x509 -new -key " + ca_key + " -days 2 -subj /CN=rogue -out " + ca),
                        sign(keys / "governance.xml", rogue / "governance.p7s"),
                        sign(rogue / "permissions.xml", rogue / "permissions.p7s")})
    if (r.status != 0) return "openssl failed: " + r.out;
  std::string args;
  for (const fs::path& f : {keys / "ca.pem", id / "cert.pem", id / "key.pem", fs::path(ca), rogue / "governance.p7s",
                            rogue / "permissions.p7s"}) {
    args += ' ';
    args += f.string();
  }
  return args;
}

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gondola-security-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(Security, OnlyTheCommandingIdentityCommandsAndTheCommandIsNotPlaintext) {
  const fs::path keys = dir_ / "keys";
  const auto init = run_command(kBin + " security init " + kDeploy + " --out " + keys.string());
  ASSERT_EQ(init.status, 0) << init.out;
  for (const char* id : {"acs", "pcm", "monitor", "ground", "ground-readonly"})
    EXPECT_TRUE(fs::exists(keys / "identities" / id / "permissions.p7s")) << id << "\n" << init.out;
  // Keys are never overwritten.
  const auto again = run_command(kBin + " security init " + kDeploy + " --out " + keys.string());
  EXPECT_NE(again.status, 0);
  EXPECT_THAT(again.out, HasSubstr("never overwrites"));

  Capture capture(dir_ / "secure.pcap");
  ASSERT_TRUE(capture.listening()) << "tcpdump on lo did not start: " << capture.error();
  const fs::path out = dir_ / "launch";
  const std::string launch_cmd = kBin + " launch " + kDeploy + " --security " + keys.string() +
                                 " --scenario sine-scan-short --duration 40 --domain 209 --quiet --out " +
                                 out.string() + " > " + out.string() + ".log 2>&1";
  BackgroundCommand launch(launch_cmd);
  std::this_thread::sleep_for(std::chrono::seconds(7));

  const std::string as_ground = " --domain 209 --security " + keys.string();
  const std::string as_readonly = as_ground + " --identity ground-readonly";
  const auto scan = run_command(kBin + kScan + as_ground);
  EXPECT_EQ(scan.status, 0) << scan.out;
  EXPECT_THAT(scan.out, HasSubstr("accepted"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto scanning = mode_status(as_readonly);
  ASSERT_TRUE(scanning.contains("center_az_deg")) << scanning.dump();
  EXPECT_DOUBLE_EQ(scanning["center_az_deg"].get<double>(), kCenter) << "the ground's scan is not running";

  const auto no_identity = run_command(kBin + " cmd mode stop --to modes --domain 209 --timeout 3");
  EXPECT_EQ(no_identity.status, 3) << no_identity.out;  // no answer: nothing delivered
  EXPECT_THAT(no_identity.out, HasSubstr("--security"));
  const auto readonly = run_command(kBin + " cmd mode stop --to modes --timeout 3" + as_readonly);
  EXPECT_NE(readonly.status, 0) << readonly.out;
  EXPECT_THAT(readonly.out, HasSubstr("'ground-readonly' may not publish"));
  const std::string rogue_args = forge_commanding_permissions(keys, dir_ / "rogue");
  ASSERT_EQ(rogue_args.rfind(" ", 0), 0u) << rogue_args;
  const auto rogue = run_command(std::string(ROGUE_COMMANDER) + " 209" + rogue_args + " 3");
  EXPECT_EQ(rogue.status, 0) << rogue.out;
  EXPECT_THAT(rogue.out, HasSubstr("matched 0"));
  const auto cyclone = run_command(std::string(CYCLONE_PEER) + " command 209 0 4");
  EXPECT_NE(cyclone.status, 0) << cyclone.out;
  EXPECT_THAT(cyclone.out, HasSubstr("no reader of cmd/modes/command"));

  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto still = mode_status(as_readonly);
  ASSERT_TRUE(still.contains("mode")) << still.dump();
  EXPECT_EQ(still["mode"], scanning["mode"]) << "a stop got through: " << still.dump();
  EXPECT_DOUBLE_EQ(still["center_az_deg"].get<double>(), kCenter);

  const int launch_status = launch.wait();
  const std::string secure_capture = capture.finish();
  EXPECT_EQ(launch_status, 0) << "launcher log: " << out.string() << ".log";
  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in) << "no report; launcher log: " << out.string() << ".log";
  const auto report = nlohmann::json::parse(in);
  for (const char* process : {"acs", "pcm"}) {
    std::set<std::string> denied;
    for (const auto& e : report["processes"][process]["report"]["events"])
      if (e["key"] == "participant_denied") denied.insert(e["text"].get<std::string>());
    std::string all;
    for (const auto& d : denied) all += d + "\n";
    EXPECT_GE(denied.size(), 3u) << process << " did not report gondola cmd, the rogue and the Cyclone peer:\n" << all;
    EXPECT_THAT(all, HasSubstr("'gondola cmd': no DDS Security identity")) << process;
    EXPECT_THAT(all, ::testing::ContainsRegex("'rogue commander' \\(.*ground-readonly.*\\): permissions refused"))
        << process << ":\n" << all;
    if (std::string(process) == "pcm") std::printf("pcm reported:\n%s", all.c_str());
  }
  const auto& modes = report["processes"]["pcm"]["report"]["components"]["modes"];
  // Two commands reached the modes: the scenario's own (at 0.5 s, refused when the handshakes
  // have not yet brought the first pointing sample, as on a busy host) and the ground's; no third.
  EXPECT_EQ(modes["commands_accepted"].get<double>() + modes["commands_refused"].get<double>(), 2.0) << modes.dump();
  EXPECT_GE(modes["commands_accepted"].get<double>(), 1.0) << modes.dump();

  // The capture saw the traffic: telemetry (signed, not encrypted) tells the ground's scan ...
  EXPECT_NE(secure_capture.find("sine c 211.12"), std::string::npos)
      << "the capture (" << secure_capture.size() << " bytes) holds no telemetry of the scan";
  // ... but the command itself never crossed in the clear.
  EXPECT_EQ(secure_capture.find(command_bytes()), std::string::npos) << "the command's payload is plaintext";

  // The same command without security, to one process: its bytes are on the wire.
  Capture open_capture(dir_ / "open.pcap");
  ASSERT_TRUE(open_capture.listening()) << open_capture.error();
  const std::string run_cmd = kBin + " run " + kDeploy +
                              " --process pcm --realtime --duration 12 --domain 210 --quiet > " + dir_.string() +
                              "/open.log 2>&1";
  BackgroundCommand pcm(run_cmd);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const auto open_scan = run_command(kBin + kScan + " --domain 210 --timeout 5");
  const int run_status = pcm.wait();
  EXPECT_NE(open_scan.status, 3) << "pcm did not answer: " << open_scan.out;
  EXPECT_NE(open_capture.finish().find(command_bytes()), std::string::npos)
      << "without security the command's bytes should be in the capture; the search is broken";
  EXPECT_EQ(run_status, 0);
  std::printf("secure capture %zu bytes; %s", secure_capture.size(), scan.out.c_str());
}

}  // namespace
