#pragma once
// A sensor that says, latency_s after an instant, where the gondola pointed then: a star camera
// (az/el of the boresight) or the differential GPS (azimuth of its antenna baseline). It measures
// at rate_hz, with white noise of sigma_arcsec in each coordinate, on the sky (sigma_on_sky: so
// sigma_arcsec / cos(el) in azimuth, a star camera) or in azimuth itself (the DGPS). A measurement
// taken while the gondola turns faster than max_rate_dps gives no solution (a camera's smeared
// stars), nor does a sensor switched off. The plant's values are estimates (docs/pointing.md).
#include <cstdint>

#include "sim/rng.hpp"

namespace gondola::sim {

struct FixSensorConfig {
  bool enabled = true;
  double rate_hz = 1.0;
  double phase_s = 0.0;  // the first exposure, after start
  double latency_s = 0.1;
  double sigma_arcsec = 5.0;
  bool sigma_on_sky = true;
  double max_rate_dps = 1.0;
  uint64_t seed = 1;
};

struct FixReading {
  double az_deg = 0.0;  // wrapped to [0, 360)
  double el_deg = 0.0;
  bool valid = false;
  uint64_t exposures = 0;  // taken so far
};

class FixSensorModel {
 public:
  void configure(const FixSensorConfig& config) { config_ = config; }  // the seed at start()
  void start(int64_t t_ns);
  // After the physics reached t_ns, with the true pointing then: takes an exposure if one is due,
  // and returns true when a solution is delivered at t_ns (reading() has it).
  bool update(int64_t t_ns, double az_deg, double el_deg, double az_rate_dps);
  // Whether update() at t_ns would take an exposure or deliver one (a caller skips the work of
  // finding the true pointing otherwise).
  bool due(int64_t t_ns) const { return t_ns >= next_exposure_ns_ || (pending_ && t_ns >= due_ns_); }
  const FixReading& reading() const { return delivered_; }
  const FixSensorConfig& config() const { return config_; }

 private:
  FixSensorConfig config_;
  Random rng_;
  int64_t next_exposure_ns_ = 0;
  int64_t due_ns_ = 0;
  bool pending_ = false;
  FixReading taken_, delivered_;
};

}  // namespace gondola::sim
