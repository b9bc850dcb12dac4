#pragma once
// Raw Fast DDS ping-pong between two processes: the yardstick `gondola bench latency` sets
// gondola's port-to-port latency against. A plain DataWriter and DataReader on each side, with the
// bridge's own QoS profiles (Participant, gondola_sampled_writer/reader: best effort), the same
// message type (msg::LatencyProbe) and transports, each reader woken by a WaitSet; none of
// gondola's ports, taps, doorbell or bridge threads. One-way latency is half the round trip.
#include <atomic>
#include <cstdint>
#include <string>

#include "runtime/histogram.hpp"

namespace gondola::dds {

struct PingPongOptions {
  int domain = 0;
  std::string qos_file;                      // deploy/qos.xml
  double rate_hz = 13000;                    // pings released at most this often, one in flight at a time
  double seconds = 10;                       // how long the ping measures, once both directions work
  double match_timeout_s = 10;               // for the two sides to find each other
  int64_t reply_timeout_ns = 100'000'000;    // a ping unanswered this long counts as lost
};

struct PingResult {
  uint64_t pings = 0;          // measured pings sent (the warm-up's not counted)
  uint64_t replies = 0;        // answered in time
  uint64_t lost = 0;           // not answered within reply_timeout_ns
  uint64_t late_replies = 0;   // answers that came after their ping was counted lost
  Histogram round_trip_ns;     // write of the ping to the take of its answer
  Histogram half_round_trip_ns;
};

struct PongResult {
  uint64_t echoed = 0;
  uint64_t lost = 0;           // gaps in the pings' sequence numbers
  Histogram one_way_ns;        // the ping's written_ns to its take here, on the one CLOCK_MONOTONIC
};

// Topics "bench/ping" (ping -> pong) and "bench/pong" (the echo).
// The ping: waits for both directions (an answered warm-up ping), then pings for `seconds`.
// Throws std::runtime_error when the pong is not found within match_timeout_s.
void run_ping(const PingPongOptions& options, PingResult& result);
// The pong: answers every ping with the same sample until `stop` is set (checked every 50 ms).
void run_pong(const PingPongOptions& options, const std::atomic<bool>& stop, PongResult& result);

}  // namespace gondola::dds
