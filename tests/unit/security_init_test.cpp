// gondola security init (docs/security.md): each process may publish what its bridge writes and
// read what it reads, and nothing else; only the ground's commanding identity writes commands;
// the documents say so in the form Fast DDS reads; keys are never overwritten. And the flight
// side's reading of Fast DDS's security log names the participant it kept out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "runtime/dds/security.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/process/security_init.hpp"
#include "runtime/registry.hpp"

namespace gondola::process {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kDeploy = std::string(GONDOLA_SOURCE_DIR) + "/deploy/sim-distributed.xml";

const Grant& grant_of(const std::vector<Grant>& grants, const std::string& identity) {
  for (const auto& g : grants)
    if (g.identity == identity) return g;
  throw std::runtime_error("no grant for " + identity);
}

class SecurityInit : public ::testing::Test {
 protected:
  DeploymentSpec spec_ = load_checked_deployment(kDeploy, all_components());
  std::vector<Grant> grants_ = deployment_grants(spec_, all_components());
};

TEST_F(SecurityInit, EveryProcessAndBothGroundRolesHaveAnIdentity) {
  std::vector<std::string> names;
  for (const auto& g : grants_) names.push_back(g.identity);
  EXPECT_THAT(names, ::testing::ElementsAre("acs", "pcm", "monitor", "ground", "ground-readonly"));
}

TEST_F(SecurityInit, AProcessPublishesItsOutputsAndReadsItsInputsAndCommandQueues) {
  const Grant& acs = grant_of(grants_, "acs");
  const Grant& pcm = grant_of(grants_, "pcm");
  // The plant (in acs) feeds pcm; the modes (in pcm) feed acs.
  EXPECT_TRUE(acs.publish.count("plant/gyro_angles"));
  EXPECT_TRUE(pcm.subscribe.count("plant/gyro_angles"));
  EXPECT_TRUE(pcm.publish.count("modes/az_rate_request"));
  EXPECT_TRUE(acs.subscribe.count("modes/az_rate_request"));
  EXPECT_FALSE(pcm.publish.count("plant/gyro_angles"));
  // The plant's truth reaches no flight process: nothing in pcm reads it.
  EXPECT_FALSE(pcm.subscribe.count("plant/pointing"));
  EXPECT_FALSE(acs.publish.count("modes/az_rate_request"));
  // Commands: read by the process holding the component, written by no process.
  EXPECT_TRUE(pcm.subscribe.count("cmd/modes/command"));
  EXPECT_FALSE(acs.subscribe.count("cmd/modes/command"));
  for (const auto& g : grants_) {
    if (g.identity == kGroundCommanding) continue;
    for (const auto& t : g.publish) {
      EXPECT_NE(t.rfind("cmd/", 0), 0u) << g.identity << " may write " << t;
      EXPECT_NE(t, "gondola/parameter_set") << g.identity;
    }
  }
  // Every process reports its health and takes parameter sets.
  for (const char* p : {"acs", "pcm", "monitor"}) {
    EXPECT_TRUE(grant_of(grants_, p).publish.count("gondola/heartbeat")) << p;
    EXPECT_TRUE(grant_of(grants_, p).subscribe.count("gondola/parameter_set")) << p;
  }
}

TEST_F(SecurityInit, OnlyTheCommandingGroundWritesCommandsAndTheReadOnlyGroundWritesNothing) {
  EXPECT_THAT(grant_of(grants_, kGroundCommanding).publish, ::testing::ElementsAre("cmd/*", "gondola/parameter_set"));
  EXPECT_TRUE(grant_of(grants_, kGroundReadOnly).publish.empty());
  EXPECT_THAT(grant_of(grants_, kGroundReadOnly).subscribe, ::testing::ElementsAre("*"));
}

TEST(SecurityDocuments, CommandsAreEncryptedAndTheirRuleComesBeforeTheCatchAll) {
  const std::string g = governance_xml();
  EXPECT_THAT(g, HasSubstr("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"));
  const auto cmd = g.find("<topic_expression>cmd/*</topic_expression>");
  const auto set = g.find("<topic_expression>gondola/parameter_set</topic_expression>");
  const auto any = g.find("<topic_expression>*</topic_expression>");
  ASSERT_NE(cmd, std::string::npos);
  ASSERT_NE(set, std::string::npos);
  ASSERT_NE(any, std::string::npos);
  EXPECT_LT(cmd, any);  // the first matching rule applies
  EXPECT_LT(set, any);
  const auto data_kind = [&](std::size_t rule) {
    const auto at = g.find("<data_protection_kind>", rule) + std::string("<data_protection_kind>").size();
    return g.substr(at, g.find('<', at) - at);
  };
  EXPECT_EQ(data_kind(cmd), "ENCRYPT");
  EXPECT_EQ(data_kind(set), "ENCRYPT");
  EXPECT_EQ(data_kind(any), "NONE");  // telemetry: signed (metadata), not encrypted
}

TEST(SecurityDocuments, APermissionsGrantNamesItsSubjectItsTopicsAndDeniesTheRest) {
  const Grant g{"pcm", {"modes/status"}, {"plant/pointing"}};
  const std::string p = permissions_xml(g, "CN=pcm,O=gondola", "2026-01-01T00:00:00", "2027-01-01T00:00:00");
  EXPECT_THAT(p, HasSubstr("<subject_name>CN=pcm,O=gondola</subject_name>"));
  EXPECT_THAT(p, HasSubstr("<publish>\n          <topics>\n            <topic>modes/status</topic>"));
  EXPECT_THAT(p, HasSubstr("<subscribe>\n          <topics>\n            <topic>plant/pointing</topic>"));
  EXPECT_THAT(p, HasSubstr("<default>DENY</default>"));
  const std::string readonly = permissions_xml({"ground-readonly", {}, {"*"}}, "CN=x", "a", "b");
  EXPECT_THAT(readonly, ::testing::Not(HasSubstr("<publish>")));
}

TEST(SecurityInitDirectory, ANonEmptyDirectoryIsRefusedAndLeftAsItWas) {
  const fs::path dir = fs::temp_directory_path() / ("gondola-security-init-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "ca.pem") << "an older CA";
  const DeploymentSpec spec = load_checked_deployment(kDeploy, all_components());
  try {
    init_security(spec, all_components(), dir.string());
    ADD_FAILURE() << "a directory holding keys was written into";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("never overwrites"));
  }
  std::ifstream in(dir / "ca.pem");
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "an older CA");
  EXPECT_FALSE(fs::exists(dir / "identities"));
  fs::remove_all(dir);
}

TEST(SecurityInitDirectory, AFailureHalfWayLeavesNoHalfMadeDirectory) {
  const fs::path dir = fs::temp_directory_path() / ("gondola-security-half-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const DeploymentSpec spec = load_checked_deployment(kDeploy, all_components());
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", "/nonexistent", 1);  // openssl cannot be found: the first key fails
  try {
    init_security(spec, all_components(), dir.string());
    ADD_FAILURE() << "made keys without openssl";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("openssl"));
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SecurityFiles, AMissingIdentityOrFileIsNamedWithHowToMakeIt) {
  const fs::path dir = fs::temp_directory_path() / ("gondola-security-files-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "identities" / "pcm");
  try {
    dds::check_security_files({dir.string(), "acs"});
    ADD_FAILURE() << "no identity acs, yet accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no identity 'acs'"));
  }
  try {
    dds::check_security_files({dir.string(), "pcm"});
    ADD_FAILURE() << "no files, yet accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("ca.pem is missing"));
    EXPECT_THAT(e.what(), HasSubstr("gondola security init"));
  }
  fs::remove_all(dir);
}

TEST(SecurityWatch, FastDdsDenialsInItsLogNameTheParticipantOnceWithTheReason) {
  dds::SecurityWatch watch;
  watch.on_security_log(
      "Error validating remote permissions for 01.0f.aa.bb.01.00.00.00.01.00.00.00|0.0.1.c1 "
      "(Remote participant PermissionsCA differs from local).");
  watch.on_security_log("Error checking create remote writer 01.0f.aa.bb.01.00.00.00.01.00.00.00|0.0.3.2 (again)");
  watch.on_security_log("Error checking create remote writer 01.0f.cc.dd.01.00.00.00.01.00.00.00|0.0.3.2 "
                        "(cmd/modes/command topic not found in allow rule.)");
  watch.on_security_log("Some other SECURITY error that denies nobody");
  const auto denials = watch.take_denials();
  ASSERT_EQ(denials.size(), 2u);
  EXPECT_EQ(denials[0], "participant 01.0f.aa.bb.01.00.00.00.01.00.00.00: permissions refused: Remote participant "
                        "PermissionsCA differs from local");
  EXPECT_EQ(denials[1], "participant 01.0f.cc.dd.01.00.00.00.01.00.00.00: writer refused by its permissions: "
                        "cmd/modes/command topic not found in allow rule.");
  EXPECT_TRUE(watch.take_denials().empty());
}

}  // namespace
}  // namespace gondola::process
