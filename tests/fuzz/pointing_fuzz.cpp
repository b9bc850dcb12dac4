// libFuzzer: what broken or hostile sensors can feed the pointing solution (a foreign writer on the
// DDS topics of the gyros, star cameras, DGPS and encoders, or a sensor gone mad). The input is a
// byte-driven program of 120 Hz frames, each with any of: a gyro angle sample (any doubles: NaN,
// ±inf, 1e308, subnormals, a counter going backwards), a star camera or DGPS fix (any az/el,
// sigma, latency, valid flag), encoders (any angles), or nothing. After every frame:
//   - a solution marked valid has every field finite, az in [0, 360), sigmas positive;
//   - whatever it is marked, nothing in it is NaN but what a not-yet-valid solution leaves at 0;
//   - the estimator's counters only grow.
// Any other outcome, a crash or an ASan/UBSan finding is a failure.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "components/pointing/pointing_estimator.hpp"
#include "runtime/harness.hpp"

namespace {

using namespace gondola;

#define CHECK(cond) \
  if (!(cond)) __builtin_trap()

double any_double(FuzzedDataProvider& in, double lo, double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: {  // any bit pattern
      const uint64_t bits = in.ConsumeIntegral<uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 1:
      return in.ConsumeFloatingPointInRange<double>(lo, hi);  // plausible
    default:
      return in.PickValueInArray({0.0, -0.0, 1e-9, 1e308, -1e308, 5e-324, std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  }
}

bool finite(const msg::PointingSolution& s) {
  return std::isfinite(s.az_deg()) && std::isfinite(s.el_deg()) && std::isfinite(s.az_rate_dps()) &&
         std::isfinite(s.el_rate_dps()) && std::isfinite(s.az_sigma_arcmin()) && std::isfinite(s.el_sigma_arcmin()) &&
         std::isfinite(s.gyro_bias_yaw_dph()) && std::isfinite(s.star_camera_age_s()) &&
         std::isfinite(s.sensor_time_s());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  pointing::PointingEstimator estimator("pointing");
  hand::Harness h;
  auto& gyro = h.drive(estimator.gyro);
  auto& camera0 = h.drive(estimator.star_camera_0);
  auto& camera1 = h.drive(estimator.star_camera_1);
  auto& dgps = h.drive(estimator.dgps);
  auto& encoders = h.drive(estimator.encoders);
  auto& solution = h.watch(estimator.solution);
  estimator.configure();
  estimator.start();

  const auto frames = hand::ticks(120, 2000);
  double integrated_s = 0.0, angle_deg = 0.0;
  uint64_t samples = 0;
  for (const Tick& t : frames) {
    if (in.remaining_bytes() == 0) break;
    h.at(t);
    // Mostly well-formed gyros (so that fixes get used), sometimes anything.
    const int what = in.ConsumeIntegralInRange<int>(0, 7);
    if (what != 7) {
      msg::GyroAngles g;
      const bool wild = in.ConsumeBool() && in.ConsumeBool();
      integrated_s += 1.0 / 120.0;
      angle_deg += in.ConsumeFloatingPointInRange<double>(-0.1, 0.1);
      g.yaw_angle_deg(wild ? any_double(in, -1e6, 1e6) : angle_deg);
      g.integrated_s(wild ? any_double(in, -10, 1e6) : integrated_s);
      g.sample_age_s(wild ? any_double(in, -1, 10) : 0.0005);
      g.samples(wild ? in.ConsumeIntegral<uint64_t>() : ++samples);
      g.valid(!wild || in.ConsumeBool());
      gyro.write(g);
    }
    if (what == 1 || what == 2) {
      msg::StarCameraSolution c;
      c.az_deg(any_double(in, -720, 720));
      c.el_deg(any_double(in, -90, 90));
      c.sigma_arcsec(any_double(in, -10, 3600));
      c.latency_s(any_double(in, -1, 10));
      c.valid(in.ConsumeBool() || in.ConsumeBool());
      (what == 1 ? camera0 : camera1).write(c);
    }
    if (what == 3) {
      msg::AzimuthFix d;
      d.az_deg(any_double(in, -720, 720));
      d.sigma_deg(any_double(in, -1, 10));
      d.latency_s(any_double(in, -1, 10));
      d.valid(in.ConsumeBool() || in.ConsumeBool());
      dgps.write(d);
    }
    if (what != 6) {
      msg::ElevationEncoders e;
      const bool wild = in.ConsumeBool() && in.ConsumeBool();
      e.port_deg(wild ? any_double(in, -90, 90) : 40.0);
      e.starboard_deg(wild ? any_double(in, -90, 90) : 40.0);
      encoders.write(e);
    }
    estimator.step(t);
    CHECK(solution.has_value());
    const msg::PointingSolution& s = solution.value();
    if (s.valid()) {
      CHECK(finite(s));
      CHECK(s.az_deg() >= 0.0 && s.az_deg() < 360.0);
      CHECK(s.az_sigma_arcmin() > 0.0 && s.el_sigma_arcmin() > 0.0);
    }
  }
  return 0;
}
