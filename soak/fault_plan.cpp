#include "soak/fault_plan.hpp"

#include <algorithm>
#include <cstdio>

#include "runtime/hash_mix.hpp"
#include "runtime/xml_reader.hpp"

namespace gondola::soak {

const char* kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kill: return "kill";
    case FaultKind::stop: return "stop";
    case FaultKind::link_down: return "link_down";
    case FaultKind::packet_loss: return "packet_loss";
    case FaultKind::rogue: return "rogue";
  }
  return "?";
}

std::string Fault::label() const {
  char text[96];
  switch (kind) {
    case FaultKind::kill: std::snprintf(text, sizeof text, "kill %s", process.c_str()); break;
    case FaultKind::stop: std::snprintf(text, sizeof text, "stop %s %.3g s", process.c_str(), for_s); break;
    case FaultKind::link_down: std::snprintf(text, sizeof text, "link down %.3g s", for_s); break;
    case FaultKind::packet_loss: std::snprintf(text, sizeof text, "packet loss %.3g %% %.3g s", percent, for_s); break;
    case FaultKind::rogue: std::snprintf(text, sizeof text, "rogue ground x%d", count); break;
  }
  return text;
}

namespace {

// One <fault>; `timed` false inside a <cycle>, where the cycle sets the time.
Fault parse_fault(XmlReader& r, xmlNode* n, bool timed) {
  r.allowed_attributes(n, timed ? std::initializer_list<const char*>{"t_s", "kind", "process", "for_s", "percent", "count"}
                                : std::initializer_list<const char*>{"kind", "process", "for_s", "percent", "count"});
  Fault f;
  f.where = r.where(n);
  if (timed) f.at_s = r.number(n, "t_s", 0, 1e7, "s").value_or(0);
  if (timed && !r.attr(n, "t_s")) r.problem(n, "missing attribute t_s (seconds from the start of the soak, e.g. t_s=\"30\")");
  const std::string kind = r.required(n, "kind", "kill");
  const auto needs = [&](const char* attribute, const char* example) {
    if (!r.attr(n, attribute))
      r.problem(n, "kind=\"" + kind + "\" needs " + attribute + " (e.g. " + attribute + "=\"" + example + "\")");
  };
  const auto refuses = [&](std::initializer_list<const char*> attributes) {
    for (const char* a : attributes)
      if (r.attr(n, a)) r.problem(n, "kind=\"" + kind + "\" takes no " + a);
  };
  f.process = r.attr(n, "process").value_or("");
  f.for_s = r.number(n, "for_s", 0.1, 3600, "s").value_or(0);
  f.percent = r.number(n, "percent", 1, 100, "%").value_or(0);
  f.count = static_cast<int>(r.integer(n, "count", 1, 100000).value_or(0));
  if (kind == "kill") {
    f.kind = FaultKind::kill;
    needs("process", "pcm");
    refuses({"for_s", "percent", "count"});
  } else if (kind == "stop") {
    f.kind = FaultKind::stop;
    needs("process", "acs");
    needs("for_s", "2");
    refuses({"percent", "count"});
  } else if (kind == "link_down") {
    f.kind = FaultKind::link_down;
    needs("for_s", "3");
    refuses({"process", "percent", "count"});
  } else if (kind == "packet_loss") {
    f.kind = FaultKind::packet_loss;
    needs("for_s", "10");
    needs("percent", "20");
    refuses({"process", "count"});
  } else if (kind == "rogue") {
    f.kind = FaultKind::rogue;
    needs("count", "40");
    refuses({"process", "for_s", "percent"});
  } else if (!kind.empty()) {
    r.problem(n, "kind=\"" + kind + "\" is not a fault; expected " + kFaultKinds);
  }
  return f;
}

void parse_cycle(XmlReader& r, xmlNode* n, FaultPlan& plan) {
  r.allowed_attributes(n, {"from_s", "every_s", "jitter_s", "seed"});
  FaultCycle c;
  c.where = r.where(n);
  c.from_s = r.number(n, "from_s", 0, 1e7, "s").value_or(0);
  if (!r.attr(n, "every_s")) r.problem(n, "missing attribute every_s (seconds between faults, e.g. every_s=\"150\")");
  c.every_s = r.number(n, "every_s", 1, 1e6, "s").value_or(1);
  c.jitter_s = r.number(n, "jitter_s", 0, 1e6, "s").value_or(0);
  c.seed = static_cast<uint64_t>(r.integer(n, "seed", 0, 1L << 62).value_or(1));
  if (c.jitter_s >= c.every_s) r.problem(n, "jitter_s must be less than every_s, so that faults keep their order");
  for (xmlNode* k = n->children; k; k = k->next) {
    if (k->type != XML_ELEMENT_NODE) continue;
    if (is_element(k, "fault")) {
      c.faults.push_back(parse_fault(r, k, false));
    } else {
      r.unexpected_child(k, "cycle", "<fault>");
    }
  }
  if (c.faults.empty()) r.problem(n, "a <cycle> needs at least one <fault>");
  plan.cycles.push_back(std::move(c));
}

}  // namespace

FaultPlan parse_fault_plan(const std::string& xml_text, const std::string& file_name) {
  XmlDocument doc(xml_text, file_name);
  XmlReader r(file_name);
  xmlNode* root = doc.root();
  FaultPlan plan;
  plan.file = file_name;
  if (!is_element(root, "faults")) {
    r.problem(root, "the root element must be <faults>");
    r.throw_if_problems();
  }
  r.allowed_attributes(root, {"name", "settle_s"});
  plan.name = r.attr(root, "name").value_or("");
  plan.settle_s = r.number(root, "settle_s", 0, 3600, "s").value_or(plan.settle_s);
  for (xmlNode* n = root->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (is_element(n, "fault")) {
      plan.faults.push_back(parse_fault(r, n, true));
    } else if (is_element(n, "cycle")) {
      parse_cycle(r, n, plan);
    } else {
      r.unexpected_child(n, "faults", "<fault> or <cycle>");
    }
  }
  if (plan.faults.empty() && plan.cycles.empty()) r.problem(root, "no <fault> and no <cycle>: nothing to inject");
  r.throw_if_problems();
  return plan;
}

FaultPlan load_fault_plan(const std::string& path) { return parse_fault_plan(read_text_file(path, "fault"), path); }

std::vector<Fault> schedule(const FaultPlan& plan, const DeploymentSpec& deployment, double duration_s) {
  std::vector<Fault> out;
  for (const Fault& f : plan.faults)
    if (f.ends_s() <= duration_s) out.push_back(f);
  for (const FaultCycle& c : plan.cycles) {
    // Each pass takes the cycle's faults in a fresh order, drawn from the seed (Fisher-Yates).
    uint64_t state = c.seed;
    const auto draw = [&state] { return hash_mix(++state); };
    std::vector<Fault> order;
    for (int n = 0;; ++n) {
      if (order.empty()) {
        order = c.faults;
        for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[draw() % i]);
      }
      Fault f = order.front();
      order.erase(order.begin());
      f.at_s = c.from_s + n * c.every_s + c.jitter_s * static_cast<double>(draw() % 1000001) / 1e6;
      if (f.ends_s() > duration_s) break;
      out.push_back(f);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
  std::vector<DeploymentError::Problem> problems;
  const auto check_process = [&](const Fault& f) {
    if (!f.process.empty() && !deployment.find_process(f.process))
      problems.push_back({f.where, "process=\"" + f.process + "\" is not a process of " + deployment.file});
  };
  for (const Fault& f : plan.faults) check_process(f);
  for (const FaultCycle& c : plan.cycles)
    for (const Fault& f : c.faults) check_process(f);
  if (!problems.empty()) throw DeploymentError(problems);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Fault& f = out[i];
    if (i > 0 && f.at_s < out[i - 1].ends_s() + plan.settle_s) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "%s at %.1f s starts %.1f s after %s (%s) ended; the plan's settle_s is %.1f s, so that each recovery is seen on its own",
                    f.label().c_str(), f.at_s, f.at_s - out[i - 1].ends_s(), out[i - 1].label().c_str(),
                    out[i - 1].where.str().c_str(), plan.settle_s);
      problems.push_back({f.where, text});
    }
  }
  if (!problems.empty()) throw DeploymentError(problems);
  return out;
}

}  // namespace gondola::soak
