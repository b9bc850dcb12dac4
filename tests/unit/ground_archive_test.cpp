// The ground's archive (ground/archive/): FlatSamples written as a getdata dirfile and read back,
// by our reader and by getdata itself; field names, instances, texts, events, commands, and
// checkdirfile's verdict on what the recorder wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <getdata/dirfile.h>

#include "ground/archive/dirfile_reader.hpp"
#include "ground/archive/dirfile_recorder.hpp"
#include "ground/archive/field_naming.hpp"
#include "ground/ground_topics.hpp"
#include "tests/command_line.hpp"

namespace gondola::ground::archive {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr int64_t kStartNs = 1'766'664'000'000'000'000;  // 2025-12-25T12:00:00Z

struct TempDir {
  TempDir() {
    char pattern[] = "/tmp/gondola-archive-test-XXXXXX";
    path = mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string path;
};

dds::TopicLayout telemetry_layout() {
  return {"tlm/az/telemetry", "gondola::msg::AzTelemetry", false,
          {"header.seq", "header.stamp_ns", "rate_error_dps", "links[3]"}, {"note"}};
}
dds::TopicLayout heartbeat_layout() {
  return {"gondola/heartbeat", "gondola::msg::Heartbeat", true, {"header.seq", "pid", "uptime_s"}, {"process_name"}};
}
dds::TopicLayout links_layout() {
  return {"gondola/links", "gondola::msg::TopicCounts", false, {"header.seq", "direction", "samples"},
          {"process_name", "topic"}};
}

dds::FlatSample sample(const dds::TopicLayout& layout, std::vector<double> numbers, std::vector<std::string> texts,
                       int64_t utc_ns, std::string writer = "acs") {
  dds::FlatSample s;
  s.layout = &layout;
  s.numbers = std::move(numbers);
  s.texts = std::move(texts);
  s.writer_process = std::move(writer);
  s.arrival_utc_ns = utc_ns;
  s.arrival_ns = utc_ns - kStartNs;
  return s;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ArchiveFieldNames, AreGetdataLegalAndPredictable) {
  EXPECT_EQ(legal_name("tlm/az/telemetry"), "tlm_az_telemetry");
  EXPECT_EQ(legal_name("links[3]"), "links_3");
  EXPECT_EQ(legal_name("header.seq"), "header_seq");
  EXPECT_EQ(member_field(stream_name("tlm/az/telemetry", ""), "rate_error_dps"), "tlm_az_telemetry__rate_error_dps");
  EXPECT_EQ(time_field(stream_name("tlm/az/telemetry", "")), "tlm_az_telemetry_time");
  EXPECT_EQ(member_field(stream_name("gondola/heartbeat", "pcm"), "uptime_s"), "gondola_heartbeat__pcm__uptime_s");
}

TEST(ArchiveFieldNames, UnitsComeFromTheNameSuffix) {
  EXPECT_EQ(unit_of("rate_error_dps"), "deg/s");
  EXPECT_EQ(unit_of("accel_dps2"), "deg/s^2");
  EXPECT_EQ(unit_of("az_deg"), "deg");
  EXPECT_EQ(unit_of("lateness_p99_us"), "us");
  EXPECT_EQ(unit_of("uptime_s"), "s");
  EXPECT_EQ(unit_of("header.stamp_ns"), "ns");
  EXPECT_EQ(unit_of("header.seq"), "");
  EXPECT_EQ(unit_of("s"), "");  // a suffix needs a name before it
}

TEST(ArchiveFieldNames, InstancesAreNamedByTheirKeys) {
  const dds::TopicLayout hb = heartbeat_layout(), links = links_layout(), tlm = telemetry_layout();
  const dds::TopicLayout timing{"gondola/timing", "gondola::msg::TaskTiming", false, {"rate_hz"},
                                {"process_name", "task_name"}};
  EXPECT_EQ(instance_of(sample(hb, {1, 2, 3}, {"pcm"}, kStartNs)), "pcm");
  EXPECT_EQ(instance_of(sample(timing, {120}, {"pcm", "frame"}, kStartNs)), "pcm__frame");
  EXPECT_EQ(instance_of(sample(links, {1, 0, 5}, {"acs", "tlm/az/telemetry"}, kStartNs)), "acs__tlm_az_telemetry__out");
  EXPECT_EQ(instance_of(sample(links, {1, 1, 5}, {"pcm", "acs/rw_speed"}, kStartNs)), "pcm__acs_rw_speed__in");
  EXPECT_EQ(instance_of(sample(tlm, {1, 2, 3, 4}, {""}, kStartNs)), "");
  const dds::TopicLayout bad_heartbeat{"gondola/heartbeat", "other::Type", false, {"x"}, {}};
  EXPECT_THROW(instance_of(sample(bad_heartbeat, {1}, {}, kStartNs)), std::invalid_argument);
}

TEST(GroundTopics, AreTheContractsList) {
  for (const char* t : {"tlm/az/telemetry", "gondola/heartbeat", "gondola/timing", "gondola/links", "gondola/events",
                        "gondola/parameter_ack", "modes/ack"})
    EXPECT_TRUE(ground_reads(t)) << t;
  for (const char* t : {"acs/rw_speed", "plant/pointing", "cmd/modes/command", "gondola/parameter_set",
                        "gondola/lockstep", "/ack", "tlmx/a"})
    EXPECT_FALSE(ground_reads(t)) << t;
}

// 50 telemetry samples at 100 Hz interleaved with heartbeats of two processes at 4 Hz.
void record_scene(DirfileRecorder& r, const dds::TopicLayout& tlm, const dds::TopicLayout& hb) {
  for (int i = 0; i < 50; ++i) {
    const int64_t t = kStartNs + i * 10'000'000;
    r.record(sample(tlm, {double(i + 1), double(t), 0.001 * i, -double(i)}, {i < 20 ? "first" : "second\tline"}, t));
    if (i % 25 == 0) {
      r.record(sample(hb, {double(i), 100, 0.25 * i}, {"pcm"}, t + 1, "pcm"));
      r.record(sample(hb, {double(i), 200, 0.5 * i}, {"acs"}, t + 2, "acs"));
    }
  }
}

TEST(DirfileRecorder, ReadsBackEveryValueInArrivalOrder) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout(), hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    record_scene(r, tlm, hb);
    r.close();
    EXPECT_EQ(r.counts().samples, 54u);
    EXPECT_EQ(r.counts().topics, 2u);
    EXPECT_EQ(r.counts().streams, 3u);
  }
  DirfileArchive a(dir);
  ASSERT_EQ(a.samples().size(), 54u);
  ASSERT_EQ(a.layouts().size(), 2u);
  EXPECT_EQ(a.layouts()[0]->topic, "tlm/az/telemetry");
  EXPECT_EQ(a.layouts()[0]->numbers, tlm.numbers);
  EXPECT_EQ(a.layouts()[0]->texts, tlm.texts);
  EXPECT_EQ(a.layouts()[1]->reliable, true);
  int telemetry = 0;
  int64_t previous = 0;
  for (const auto& s : a.samples()) {
    EXPECT_GE(s.arrival_utc_ns, previous);
    previous = s.arrival_utc_ns;
    if (s.layout->topic != "tlm/az/telemetry") continue;
    const int i = telemetry++;
    const int64_t t = kStartNs + i * 10'000'000;
    EXPECT_NEAR(static_cast<double>(s.arrival_utc_ns - t), 0.0, 1e3);  // FLOAT64 UNIX seconds: < 1 us
    ASSERT_EQ(s.numbers.size(), 4u);
    EXPECT_EQ(s.numbers[0], i + 1);
    EXPECT_EQ(s.numbers[2], 0.001 * i);
    EXPECT_EQ(s.numbers[3], -i);
    EXPECT_EQ(s.texts[0], i < 20 ? "first" : "second\tline");
    EXPECT_EQ(s.writer_process, "acs");
  }
  EXPECT_EQ(telemetry, 50);
}

TEST(DirfileRecorder, WritesOneRawFieldPerMemberThatGetdataReads) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout(), hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    record_scene(r, tlm, hb);
  }
  GetData::Dirfile d(dir.c_str(), GD_RDONLY);
  ASSERT_EQ(d.Error(), 0) << d.ErrorString();
  EXPECT_EQ(d.NFields(), 1u + 5u + 2u * 4u);  // INDEX, telemetry's time + 4, two heartbeats' time + 3
  EXPECT_EQ(d.EoF("tlm_az_telemetry__rate_error_dps"), 50);
  EXPECT_EQ(d.EoF("gondola_heartbeat__pcm__uptime_s"), 2);
  EXPECT_EQ(d.EoF("gondola_heartbeat__acs_time"), 2);
  EXPECT_EQ(d.EoF("tlm_az_telemetry__links_3"), 50);
  EXPECT_EQ(d.NFrames(), 50);  // the longest stream is the reference: kst2 DIR plots all of it
  double uptime[2] = {0, 0};
  ASSERT_EQ(d.GetData("gondola_heartbeat__acs__uptime_s", 0, 0, 0, 2, GetData::Float64, uptime), 2u);
  EXPECT_EQ(uptime[0], 0.0);
  EXPECT_EQ(uptime[1], 12.5);
  const std::string fields = file_text(dir + "/fields.tsv");
  EXPECT_THAT(fields, HasSubstr("tlm_az_telemetry__rate_error_dps\ttlm/az/telemetry\t\trate_error_dps\tdeg/s\n"));
  EXPECT_THAT(fields, HasSubstr("gondola_heartbeat__pcm__uptime_s\tgondola/heartbeat\tpcm\tuptime_s\ts\n"));
  EXPECT_THAT(file_text(dir + "/format"), HasSubstr("# tlm_az_telemetry__rate_error_dps  tlm/az/telemetry  -  "
                                                    "rate_error_dps  [deg/s]"));
}

// kst2 reads a dirfile's fields up to its reference's length: each stream's own dirfile has its own.
TEST(DirfileRecorder, EachStreamIsADirfileOfItsOwnLength) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout(), hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    record_scene(r, tlm, hb);
  }
  GetData::Dirfile telemetry((dir + "/tlm_az_telemetry").c_str(), GD_RDONLY);
  ASSERT_EQ(telemetry.Error(), 0) << telemetry.ErrorString();
  EXPECT_EQ(telemetry.NFrames(), 50);
  EXPECT_EQ(telemetry.NFields(), 1u + 5u);
  GetData::Dirfile pcm((dir + "/gondola_heartbeat__pcm").c_str(), GD_RDONLY);
  ASSERT_EQ(pcm.Error(), 0) << pcm.ErrorString();
  EXPECT_EQ(pcm.NFrames(), 2);
  double seq[2] = {-1, -1};
  ASSERT_EQ(pcm.GetData("gondola_heartbeat__pcm__header_seq", 0, 0, 0, 2, GetData::Float64, seq), 2u);
  EXPECT_EQ(seq[1], 25.0);
}

TEST(DirfileRecorder, CheckdirfileFindsNoProblem) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout(), hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    record_scene(r, tlm, hb);
  }
  const auto result = gondola::testing::run_command("checkdirfile " + dir);
  EXPECT_EQ(result.status, 0) << result.out;
  EXPECT_THAT(result.out, HasSubstr("Syntax OK"));
  EXPECT_THAT(result.out, HasSubstr("No problems found"));
  EXPECT_THAT(result.out, HasSubstr("Found 50 frames"));
  const auto stream = gondola::testing::run_command("checkdirfile " + dir + "/gondola_heartbeat__acs");
  EXPECT_EQ(stream.status, 0) << stream.out;
  EXPECT_THAT(stream.out, HasSubstr("Found 2 frames"));
}

TEST(DirfileRecorder, WritesATextOnlyWhenItChanges) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout(), hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    record_scene(r, tlm, hb);
    EXPECT_EQ(r.counts().text_changes, 0u);  // nothing written before a flush
  }
  std::vector<std::string> lines;
  std::ifstream in(dir + "/texts.tsv");
  for (std::string line; std::getline(in, line);)
    if (line.find("tlm_az_telemetry\t") != std::string::npos) lines.push_back(line);
  const std::string t0 = std::to_string(kStartNs), t20 = std::to_string(kStartNs + 200'000'000);
  EXPECT_THAT(lines, ElementsAre("0\t" + t0 + "\ttlm_az_telemetry\tnote\tfirst",
                                 "0\t" + t0 + "\ttlm_az_telemetry\t@writer_process\tacs",
                                 "20\t" + t20 + "\ttlm_az_telemetry\tnote\tsecond\\tline"));
}

TEST(DirfileRecorder, LogsEventsAndCommands) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout events{"gondola/events", "gondola::msg::Event", true,
                                {"header.seq", "severity", "count"}, {"component_name", "text", "key"}};
  {
    DirfileRecorder r(dir, 0);
    r.record(sample(events, {1, 2, 3}, {"az", "rate error 0.3 deg/s\nabove limit", "rate_limit"}, kStartNs, "acs"));
    r.command_log({kStartNs + 5'000'000'000, "operator@127.0.0.1", R"({"kind":"mode","mode":"stop"})", "accepted"});
    r.close();
    EXPECT_EQ(r.counts().events, 1u);
  }
  EXPECT_THAT(file_text(dir + "/events.log"),
              HasSubstr("2025-12-25T12:00:00.000000000Z\tacs\taz\twarning\trate_limit\tcount=3\t"
                        "rate error 0.3 deg/s\\nabove limit\n"));
  EXPECT_THAT(file_text(dir + "/commands.log"),
              HasSubstr(R"("answer":"accepted","t":1766664005.0,"utc":"2025-12-25T12:00:05.000000000Z",)"
                        R"("what":"{\"kind\":\"mode\",\"mode\":\"stop\"}","who":"operator@127.0.0.1"})"));
  DirfileArchive a(dir);
  ASSERT_EQ(a.samples().size(), 1u);
  EXPECT_EQ(a.samples()[0].texts[1], "rate error 0.3 deg/s\nabove limit");
}

TEST(DirfileRecorder, ItsThreadFlushesWhileTheCallerGoesOn) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout tlm = telemetry_layout();
  DirfileRecorder r(dir, 0.05);
  for (int i = 0; i < 10; ++i) r.record(sample(tlm, {double(i), 0, 0, 0}, {""}, kStartNs + i));
  // Another reader (kst2 would be another process) sees the samples without flush() or close().
  gd_off64_t seen = 0;
  for (int tries = 0; tries < 200 && seen < 10; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    GetData::Dirfile d(dir.c_str(), GD_RDONLY);
    if (d.Error() == 0) seen = d.EoF("tlm_az_telemetry__header_seq");
  }
  EXPECT_EQ(seen, 10);
}

TEST(DirfileRecorder, InstancesWhoseNamesSanitizeAlikeStayApart) {
  TempDir tmp;
  const std::string dir = tmp.path + "/archive";
  const dds::TopicLayout hb = heartbeat_layout();
  {
    DirfileRecorder r(dir, 0);
    r.record(sample(hb, {1, 10, 0.5}, {"cam-a"}, kStartNs));
    r.record(sample(hb, {1, 20, 0.5}, {"cam_a"}, kStartNs + 1));
    r.record(sample(hb, {2, 20, 0.75}, {"cam_a"}, kStartNs + 2));
  }
  GetData::Dirfile d(dir.c_str(), GD_RDONLY);
  EXPECT_EQ(d.EoF("gondola_heartbeat__cam_a__pid"), 1);
  EXPECT_EQ(d.EoF("gondola_heartbeat__cam_a_2__pid"), 2);
  EXPECT_THAT(file_text(dir + "/fields.tsv"), HasSubstr("gondola_heartbeat__cam_a_2__pid\tgondola/heartbeat\tcam_a\tpid"));
  DirfileArchive a(dir);
  ASSERT_EQ(a.samples().size(), 3u);
  EXPECT_EQ(a.samples()[0].texts[0], "cam-a");
  EXPECT_EQ(a.samples()[2].texts[0], "cam_a");
}

TEST(DirfileRecorder, NeverWritesIntoAnArchiveThatExists) {
  TempDir tmp;
  std::ofstream(tmp.path + "/format") << "/VERSION 10\n";
  try {
    DirfileRecorder r(tmp.path, 0);
    FAIL() << "recorded into a directory that holds a format file";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not empty"));
  }
}

TEST(DirfileRecorder, RefusesASampleOfAnotherLayoutOnTheSameTopic) {
  TempDir tmp;
  const dds::TopicLayout tlm = telemetry_layout();
  dds::TopicLayout other = tlm;
  other.numbers.pop_back();
  DirfileRecorder r(tmp.path + "/a", 0);
  r.record(sample(tlm, {1, 2, 3, 4}, {""}, kStartNs));
  r.record(sample(other, {1, 2, 3}, {""}, kStartNs + 1));
  r.close();
  EXPECT_EQ(r.counts().samples, 1u);
  EXPECT_EQ(r.counts().refused, 1u);
}

TEST(DirfileArchive, SaysWhatIsWrongWithADirectory) {
  TempDir tmp;
  const auto message = [](const std::string& dir) {
    try {
      DirfileArchive a(dir);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message(tmp.path + "/missing"), HasSubstr("does not exist"));
  EXPECT_THAT(message(tmp.path), HasSubstr("is not a dirfile: it has no format file"));
  {
    GetData::Dirfile d((tmp.path + "/foreign").c_str(), GD_RDWR | GD_CREAT);
    d.MetaFlush();
  }
  EXPECT_THAT(message(tmp.path + "/foreign"), HasSubstr("not an archive gondola record wrote"));
}

}  // namespace
}  // namespace gondola::ground::archive
