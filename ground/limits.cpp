#include "ground/limits.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <tinyxml2.h>

namespace gondola::ground {

const char* level_name(Level level) {
  switch (level) {
    case Level::ok: return "ok";
    case Level::yellow: return "yellow";
    case Level::red: return "red";
  }
  return "?";
}

namespace {
// How far outside its band [low, high] the value is (> 0 outside, <= 0 inside).
double outside(double v, const std::optional<double>& low, const std::optional<double>& high) {
  double d = -INFINITY;
  if (low) d = std::max(d, *low - v);
  if (high) d = std::max(d, v - *high);
  return d;
}
}  // namespace

Level Limit::level(double v, Level previous) const {
  if (!std::isfinite(v)) return Level::red;
  // A band that was entered is kept until the value is `hysteresis` back inside its bound.
  const double keep_margin = hysteresis;
  const double red_out = outside(v, red_low, red_high);
  if (red_out > 0 || (previous == Level::red && red_out > -keep_margin)) return Level::red;
  const double yellow_out = outside(v, yellow_low, yellow_high);
  if (yellow_out > 0 || (previous >= Level::yellow && yellow_out > -keep_margin)) return Level::yellow;
  return Level::ok;
}

namespace {
std::string where(const std::string& path, const tinyxml2::XMLElement* e) {
  return path + ":" + std::to_string(e->GetLineNum());
}

std::optional<double> bound(const std::string& path, const tinyxml2::XMLElement* e, const char* name) {
  const char* text = e->Attribute(name);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw std::runtime_error(where(path, e) + ": " + name + "=\"" + text + "\" is not a finite number");
  return v;
}
}  // namespace

std::map<std::string, Limit> read_limits(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(path + ": cannot read the limits file (" + std::string(doc.ErrorStr()) + ")");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "limits")
    throw std::runtime_error(path + ": the root element must be <limits>");
  static const std::set<std::string> known = {"channel", "yellow_low", "yellow_high", "red_low",
                                              "red_high", "hysteresis", "unit"};
  std::map<std::string, Limit> out;
  for (const auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "limit")
      throw std::runtime_error(where(path, e) + ": unknown element <" + e->Name() + ">; expected <limit>");
    for (const auto* a = e->FirstAttribute(); a; a = a->Next())
      if (!known.count(a->Name()))
        throw std::runtime_error(where(path, e) + ": unknown attribute " + a->Name() +
                                 "; expected channel, yellow_low, yellow_high, red_low, red_high, hysteresis, unit");
    Limit l;
    const char* channel = e->Attribute("channel");
    if (!channel || std::string(channel).find(':') == std::string::npos)
      throw std::runtime_error(where(path, e) + ": channel=\"topic:member\" is required (e.g. tlm/az/telemetry:rate_error_dps)");
    l.channel = channel;
    l.yellow_low = bound(path, e, "yellow_low");
    l.yellow_high = bound(path, e, "yellow_high");
    l.red_low = bound(path, e, "red_low");
    l.red_high = bound(path, e, "red_high");
    l.hysteresis = bound(path, e, "hysteresis").value_or(0.0);
    if (l.hysteresis < 0) throw std::runtime_error(where(path, e) + ": hysteresis must be >= 0");
    if (const char* unit = e->Attribute("unit")) l.unit = unit;
    if (!l.yellow_low && !l.yellow_high && !l.red_low && !l.red_high)
      throw std::runtime_error(where(path, e) + ": " + l.channel + " has no bound (give yellow_* and/or red_*)");
    if ((l.yellow_high && l.red_high && *l.yellow_high > *l.red_high) ||
        (l.yellow_low && l.red_low && *l.yellow_low < *l.red_low))
      throw std::runtime_error(where(path, e) + ": " + l.channel + "'s yellow band lies outside its red band");
    if (!out.emplace(l.channel, l).second)
      throw std::runtime_error(where(path, e) + ": " + l.channel + " has a limit already");
  }
  return out;
}

}  // namespace gondola::ground
