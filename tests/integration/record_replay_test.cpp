// gondola record and gondola replay as an operator runs them: `gondola launch` of the
// distributed deployment (sine-scan-short) on DDS domain 61 while `gondola record` archives it and
// `gondola topic echo tlm/az/telemetry` prints what DDS delivered; the archive read back with
// getdata itself, field by field, against the echo. Then `gondola replay` of that archive onto
// domain 62 while another echo prints the replayed samples: the recorded values, at the recorded
// spacing (the 10 %, on medians and means of many intervals).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include <getdata/dirfile.h>
#include <nlohmann/json.hpp>

#include "ground/archive/field_naming.hpp"
#include "runtime/clock.hpp"
#include "tests/command_line.hpp"

namespace gondola {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;
const std::string kStream = "tlm_az_telemetry";

// {"header":{"seq":9},"enabled":true} -> {"header.seq": 9, "enabled": 1}, as the feed flattens.
void flatten(const json& j, const std::string& prefix, std::map<std::string, double>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) flatten(value, prefix.empty() ? key : prefix + "." + key, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], prefix + "[" + std::to_string(i) + "]", out);
  } else if (j.is_boolean()) {
    out[prefix] = j.get<bool>() ? 1.0 : 0.0;
  } else if (j.is_number()) {
    out[prefix] = j.get<double>();
  } else if (j.is_string() && (j == "nan" || j == "inf" || j == "-inf")) {
    out[prefix] = j == "nan" ? std::nan("") : (j == "inf" ? INFINITY : -INFINITY);
  }  // texts: not in the RAW fields
}

struct EchoedSample {
  std::map<std::string, double> members;
  int64_t arrival_ns = 0;  // when the test read its line
};

// seq -> sample, from JSON lines.
std::map<uint64_t, EchoedSample> read_echo(const std::string& path) {
  std::map<uint64_t, EchoedSample> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '{') continue;
    EchoedSample s;
    flatten(json::parse(line), "", s.members);
    out[static_cast<uint64_t>(s.members.at("header.seq"))] = s;
  }
  return out;
}

// Runs `command` and stamps each line it prints with CLOCK_MONOTONIC as it arrives (topic echo
// flushes every line): the replayed samples' spacing as a reader saw it.
std::map<uint64_t, EchoedSample> echo_with_arrival(const std::string& command) {
  std::map<uint64_t, EchoedSample> out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::string line;
  char buffer[8192];
  while (std::fgets(buffer, sizeof buffer, pipe)) {
    line += buffer;
    if (line.empty() || line.back() != '\n') continue;
    const int64_t now = monotonic_ns();
    if (line[0] == '{') {
      EchoedSample s;
      flatten(json::parse(line), "", s.members);
      s.arrival_ns = now;
      out[static_cast<uint64_t>(s.members.at("header.seq"))] = s;
    }
    line.clear();
  }
  pclose(pipe);
  return out;
}

// One stream of the archive as getdata reads it: every field of `members`, and the time field.
struct ArchivedStream {
  std::vector<double> time_s;
  std::map<std::string, std::vector<double>> fields;  // by member path
};

ArchivedStream read_archive(const std::string& dir, const std::vector<std::string>& members) {
  ArchivedStream out;
  GetData::Dirfile d(dir.c_str(), GD_RDONLY);
  EXPECT_EQ(d.Error(), 0) << d.ErrorString();
  const auto read = [&](const std::string& field) {
    const gd_off64_t n = d.EoF(field.c_str());
    EXPECT_EQ(d.Error(), 0) << field << ": " << d.ErrorString();
    std::vector<double> v(static_cast<std::size_t>(std::max<gd_off64_t>(n, 0)));
    if (!v.empty()) {
      EXPECT_EQ(d.GetData(field.c_str(), 0, 0, 0, v.size(), GetData::Float64, v.data()), v.size()) << field;
    }
    return v;
  };
  out.time_s = read(ground::archive::time_field(kStream));
  for (const auto& m : members) out.fields[m] = read(ground::archive::member_field(kStream, m));
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(RecordReplay, TheArchiveHoldsWhatDdsDeliveredAndReplaysItAtItsPace) {
  const fs::path tmp = fs::temp_directory_path() / ("gondola-record-replay-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string archive = (tmp / "archive").string();
  const std::string g = kGondola + " ";
  // Another run of this test (another worktree's) on the same domains would mix with this one.
  for (const char* domain : {"61", "62"}) {
    const auto busy = gondola::testing::run_command(g + "topic list --seconds 1 --domain " + domain);
    ASSERT_THAT(busy.out, HasSubstr("no topics on domain")) << "DDS domain " << domain << " is in use:\n" << busy.out;
  }
  {
    // The tools first (they wait for discovery), then the deployment: 60 s of the sine scan.
    gondola::testing::BackgroundCommand record(g + "record --domain 61 " + archive + " --seconds 64 > " +
                                               (tmp / "record.log").string() + " 2>&1");
    gondola::testing::BackgroundCommand echo(g + "topic echo tlm/az/telemetry --domain 61 --seconds 64 --discovery 30 > " +
                                             (tmp / "echo.jsonl").string() + " 2> " + (tmp / "echo.err").string());
    const auto launch = gondola::testing::run_command(g + "launch " + kSource +
                                                      "/deploy/sim-distributed.xml --scenario sine-scan-short "
                                                      "--duration 60 --domain 61 --quiet --out " +
                                                      (tmp / "launch").string());
    EXPECT_EQ(launch.status, 0) << launch.out;
    EXPECT_EQ(record.wait(), 0) << gondola::testing::run_command("cat " + (tmp / "record.log").string()).out;
    EXPECT_EQ(echo.wait(), 0);
  }

  // The archive against the echo, sample by sample (by header.seq), every member field by field.
  const auto echoed = read_echo((tmp / "echo.jsonl").string());
  ASSERT_GT(echoed.size(), 300u) << "the echo saw too little to compare with";
  std::vector<std::string> members;
  for (const auto& [name, value] : echoed.begin()->second.members) members.push_back(name);
  const ArchivedStream recorded = read_archive(archive, members);
  const std::vector<double>& seqs = recorded.fields.at("header.seq");
  ASSERT_GT(seqs.size(), 300u);
  std::map<uint64_t, std::size_t> frame_of_seq;
  for (std::size_t i = 0; i < seqs.size(); ++i) frame_of_seq[static_cast<uint64_t>(seqs[i])] = i;
  EXPECT_EQ(frame_of_seq.size(), seqs.size()) << "a seq recorded twice";
  // The rule: the two tools start and stop at slightly different times, so a sample only one of
  // them saw is allowed before the later of their first samples or after the earlier of their
  // last; between those, each saw exactly what the other saw.
  const uint64_t overlap_first = std::max(echoed.begin()->first, frame_of_seq.begin()->first);
  const uint64_t overlap_last = std::min(echoed.rbegin()->first, frame_of_seq.rbegin()->first);
  ASSERT_LT(overlap_first, overlap_last);
  std::size_t compared = 0;
  for (uint64_t seq = overlap_first; seq <= overlap_last; ++seq) {
    const auto e = echoed.find(seq);
    const auto a = frame_of_seq.find(seq);
    ASSERT_EQ(e != echoed.end(), a != frame_of_seq.end())
        << "seq " << seq << " inside the overlap was seen by " << (e != echoed.end() ? "the echo" : "the archive")
        << " only";
    if (e == echoed.end()) continue;
    for (const auto& m : members)
      ASSERT_TRUE(same_value(recorded.fields.at(m)[a->second], e->second.members.at(m)))
          << m << " of seq " << seq << ": archive " << recorded.fields.at(m)[a->second] << ", echo "
          << e->second.members.at(m);
    ++compared;
  }
  EXPECT_GT(compared, 400u) << "the overlap should be most of the 60 s run (~9.3 Hz)";
  std::printf("archive: %zu samples, echo: %zu, overlap seq %llu..%llu, %zu compared, %zu members each\n", seqs.size(),
              echoed.size(), static_cast<unsigned long long>(overlap_first),
              static_cast<unsigned long long>(overlap_last), compared, members.size());

  // A range the archive does not have is refused before anything is published.
  const auto beyond = gondola::testing::run_command(g + "replay " + archive + " --domain 62 --from 1000");
  EXPECT_EQ(beyond.status, 2) << beyond.out;
  EXPECT_THAT(beyond.out, HasSubstr("--from 1000 is beyond the archive's end: it lasts "));
  const auto backwards = gondola::testing::run_command(g + "replay " + archive + " --domain 62 --from 20 --to 10");
  EXPECT_EQ(backwards.status, 2) << backwards.out;
  EXPECT_THAT(backwards.out, HasSubstr("--to 10 must be after --from 20.0"));

  // The replay of seconds 10..40 of the archive at twice its pace onto domain 62, read there by
  // another echo.
  const double from_s = 10, to_s = 40, speed = 2;
  std::vector<std::size_t> window;  // frames of the stream inside the replayed range
  // The archive's start is its first sample of any stream: read it from the recorder's index.
  double archive_start_s = INFINITY;
  {
    std::ifstream in(archive + "/index.json");
    const json index = json::parse(in);
    GetData::Dirfile d(archive.c_str(), GD_RDONLY);
    for (const auto& s : index.at("streams")) {
      const std::string field = s.at("time_field").get<std::string>();
      double t = 0;
      if (d.EoF(field.c_str()) > 0 && d.GetData(field.c_str(), 0, 0, 0, 1, GetData::Float64, &t) == 1)
        archive_start_s = std::min(archive_start_s, t);
    }
  }
  for (std::size_t i = 0; i < recorded.time_s.size(); ++i) {
    const double t = recorded.time_s[i] - archive_start_s;
    if (t >= from_s + 1e-3 && t <= to_s - 1e-3) window.push_back(i);  // clear of the range's ends (rounding)
  }
  ASSERT_GT(window.size(), 200u);
  gondola::testing::BackgroundCommand replay(g + "replay " + archive + " --domain 62 --from 10 --to 40 --speed 2 --wait 3 > " +
                                             (tmp / "replay.log").string() + " 2>&1");
  const auto replayed = echo_with_arrival(g + "topic echo tlm/az/telemetry --domain 62 --discovery 30 --seconds 60 --count " +
                                          std::to_string(window.size()) + " 2>/dev/null");
  EXPECT_EQ(replay.wait(), 0) << gondola::testing::run_command("cat " + (tmp / "replay.log").string()).out;
  // Best effort: the first samples may go before the echo's side of the match is complete.
  ASSERT_GT(replayed.size(), window.size() * 9 / 10) << "replayed " << replayed.size() << " of " << window.size();

  std::vector<double> recorded_intervals, replayed_intervals;
  std::size_t matched = 0;
  for (std::size_t k = 0; k < window.size(); ++k) {
    const std::size_t frame = window[k];
    const auto seq = static_cast<uint64_t>(seqs[frame]);
    const auto r = replayed.find(seq);
    if (r == replayed.end()) continue;
    ++matched;
    for (const auto& m : members)
      ASSERT_TRUE(same_value(recorded.fields.at(m)[frame], r->second.members.at(m)))
          << m << " of replayed seq " << seq << ": " << r->second.members.at(m) << ", recorded "
          << recorded.fields.at(m)[frame];
    if (k == 0) continue;
    const auto previous = replayed.find(static_cast<uint64_t>(seqs[window[k - 1]]));
    if (previous == replayed.end()) continue;
    recorded_intervals.push_back((recorded.time_s[frame] - recorded.time_s[window[k - 1]]) / speed);
    replayed_intervals.push_back(static_cast<double>(r->second.arrival_ns - previous->second.arrival_ns) * 1e-9);
  }
  ASSERT_GT(recorded_intervals.size(), 150u);
  const double recorded_median = median(recorded_intervals), replayed_median = median(replayed_intervals);
  double recorded_sum = 0, replayed_sum = 0;
  for (double x : recorded_intervals) recorded_sum += x;
  for (double x : replayed_intervals) replayed_sum += x;
  std::printf("replay: %zu of %zu samples matched; interval median %.4f s replayed vs %.4f s recorded / speed, "
              "mean %.4f vs %.4f\n",
              matched, window.size(), replayed_median, recorded_median, replayed_sum / replayed_intervals.size(),
              recorded_sum / recorded_intervals.size());
  EXPECT_NEAR(replayed_median, recorded_median, 0.1 * recorded_median);
  EXPECT_NEAR(replayed_sum, recorded_sum, 0.1 * recorded_sum);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace gondola
