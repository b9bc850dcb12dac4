// `gondola sky`: sidereal time and the az/el of a sky position or of the sun, for a site and a
// UTC, as one JSON line (the same library calls the 120 Hz code makes: sky/).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "sky/angles.hpp"
#include "sky/iso8601.hpp"
#include "sky/observer.hpp"
#include "sky/sun.hpp"

namespace gondola::app {
namespace {

sky::TimeScales utc_of(const cli::Args& args, double ut1_minus_utc_s) {
  const auto text = args.get("--utc");
  if (!text) throw cli::UsageError(std::string("--utc is required, e.g. --utc ") + sky::kIso8601Example);
  sky::CivilUtc civil;
  try {
    civil = sky::parse_iso8601_utc(*text);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--utc: ") + e.what());
  }
  sky::TimeScales t;
  const sky::TimeError err = sky::time_scales_from_civil(civil, ut1_minus_utc_s, t);
  if (err != sky::TimeError::none)
    throw cli::UsageError("--utc " + *text + ": " + sky::time_error_text(err) + "; expected the form " +
                          sky::kIso8601Example);
  return t;
}

// The target: --radec RA DEC, or --ra RA --dec DEC; nullopt for --sun.
std::optional<sky::RaDec> target_of(const cli::Args& args) {
  const auto radec = args.values("--radec");
  const bool split = args.get("--ra") || args.get("--dec");
  const int given = (radec.empty() ? 0 : 1) + (split ? 1 : 0) + (args.flag("--sun") ? 1 : 0);
  if (given != 1) throw cli::UsageError("give exactly one target: --radec RA_DEG DEC_DEG, --ra/--dec, or --sun");
  if (args.flag("--sun")) return std::nullopt;
  if (!radec.empty())
    return sky::RaDec{sky::wrap_360(cli::number_in_range("--radec RA", radec[0], -360.0, 360.0)),
                      cli::number_in_range("--radec DEC", radec[1], -90.0, 90.0)};
  if (!args.get("--ra") || !args.get("--dec")) throw cli::UsageError("--ra and --dec go together");
  return sky::RaDec{sky::wrap_360(args.number_in("--ra", 0.0, -360.0, 360.0)), args.number_in("--dec", 0.0, -90.0, 90.0)};
}

// Degrees to 1e-9 (4 uas): enough digits for any check, few enough to read.
double tidy(double deg) { return std::round(deg * 1e9) / 1e9; }

}  // namespace

int cmd_sky(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--sun"}, {"--lat", "--lon", "--alt", "--utc", "--dut1", "--ra", "--dec"}, {{"--radec", 2}});
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument " + args.positional()[0]);
  if (!args.get("--lat") || !args.get("--lon")) throw cli::UsageError("--lat and --lon are required");
  const sky::Site site{args.number_in("--lat", 0.0, -90.0, 90.0), args.number_in("--lon", 0.0, -180.0, 360.0),
                       args.number_in("--alt", 36000.0, -1000.0, 100000.0)};
  const double ut1_minus_utc_s = args.number_in("--dut1", 0.0, -sky::kMaxUt1MinusUtcS, sky::kMaxUt1MinusUtcS);
  const sky::TimeScales t = utc_of(args, ut1_minus_utc_s);
  const std::optional<sky::RaDec> target = target_of(args);

  sky::ObserverFrame frame;
  if (!sky::refresh_frame(t, site, frame)) throw std::runtime_error("ERFA refused the date or the site");
  const sky::AzEl azel = target ? sky::icrs_to_horizon(frame, *target) : sky::sun_horizon(frame);

  nlohmann::ordered_json j;
  j["utc"] = sky::format_iso8601_utc(sky::civil_of(t, 3), 3);
  j["lat_deg"] = site.lat_deg;
  j["lon_deg"] = site.lon_deg;
  j["alt_m"] = site.alt_m;
  j["ut1_minus_utc_s"] = ut1_minus_utc_s;
  j["lst_deg"] = tidy(sky::local_sidereal_deg(frame));
  j["target"] = target ? "radec" : "sun";
  if (target) {
    j["ra_deg"] = target->ra_deg;
    j["dec_deg"] = target->dec_deg;
  }
  j["az_deg"] = tidy(azel.az_deg);
  j["el_deg"] = tidy(azel.el_deg);
  if (t.leap_seconds_dubious) j["warning"] = "date beyond ERFA's leap-second table: TAI-UTC may be off";
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

}  // namespace gondola::app
