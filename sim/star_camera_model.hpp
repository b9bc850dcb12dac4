#pragma once
// A star camera: it exposes at rate_hz and, latency_s after the middle of each exposure, reports
// where the boresight pointed then, with white noise of sigma_arcsec on the sky in each
// coordinate (so sigma_arcsec / cos(el) in azimuth). An exposure taken while the gondola turns
// faster than max_rate_dps smears the stars and gives no solution, as does a camera switched off.
// Defaults are estimates for a SPIDER-class daytime camera (docs/pointing.md): ~1 Hz, ~100 ms from
// exposure to solution, a few arcsec, solving only near the scan's turn-arounds.
#include <cstdint>

#include "sim/rng.hpp"

namespace gondola::sim {

struct StarCameraConfig {
  bool enabled = true;
  double rate_hz = 1.0;
  double phase_s = 0.0;  // the first exposure, after start
  double latency_s = 0.1;
  double sigma_arcsec = 5.0;
  double max_rate_dps = 1.0;
  uint64_t seed = 1;
};

struct StarCameraReading {
  double az_deg = 0.0;  // wrapped to [0, 360)
  double el_deg = 0.0;
  bool valid = false;
  uint64_t exposures = 0;  // taken so far
};

class StarCameraModel {
 public:
  void configure(const StarCameraConfig& config) { config_ = config; }  // the seed at start()
  void start(int64_t t_ns);
  // After the physics reached t_ns, with the true pointing then: takes an exposure if one is due,
  // and returns true when a solution is delivered at t_ns (reading() has it).
  bool update(int64_t t_ns, double az_deg, double el_deg, double az_rate_dps);
  // Whether update() at t_ns would take an exposure or deliver one (a caller skips the work of
  // finding the true pointing otherwise).
  bool due(int64_t t_ns) const { return t_ns >= next_exposure_ns_ || (pending_ && t_ns >= due_ns_); }
  const StarCameraReading& reading() const { return delivered_; }
  const StarCameraConfig& config() const { return config_; }

 private:
  StarCameraConfig config_;
  Random rng_;
  int64_t next_exposure_ns_ = 0;
  int64_t due_ns_ = 0;
  bool pending_ = false;
  StarCameraReading taken_, delivered_;
};

}  // namespace gondola::sim
