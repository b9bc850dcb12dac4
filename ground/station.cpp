#include "ground/station.hpp"

#include <civetweb.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "ground/command_desk.hpp"
#include "ground/ground_model.hpp"
#include "ground/ground_topics.hpp"
#include "runtime/clock.hpp"

namespace gondola::ground {

using nlohmann::json;

namespace {
constexpr int64_t kSamplesEveryNs = 100'000'000;  // the page's plots: 10 updates a second
constexpr int64_t kStatusEveryNs = 500'000'000;
constexpr std::size_t kMaxBodyBytes = 64 * 1024;

double utc_now_s() { return static_cast<double>(wall_ns()) * 1e-9; }

// Samples of one topic waiting for the next "samples" message.
struct Batch {
  json t = json::array(), numbers = json::array(), texts = json::array();
};

json layout_json(const dds::TopicLayout& l) {
  return {{"type", "layout"}, {"topic", l.topic}, {"type_name", l.type}, {"numbers", l.numbers}, {"texts", l.texts}};
}

json event_json(const EventEntry& e) {
  return {{"type", "event"}, {"t", e.utc_s}, {"process", e.process}, {"component", e.component},
          {"severity", e.severity}, {"key", e.key}, {"text", e.text}, {"count", e.count}};
}

// The names of the telemetry's coded members (the codes are the IDL comments' of idl/).
json enums_json() {
  return {{"gondola::msg::ModeStatus.mode", {"stop", "goto", "sine_scan", "science_scan"}},
          {"gondola::msg::ModeStatus.region",
           {"none", "beyond_left", "left_turn_around", "moving_right", "moving_left", "right_turn_around", "beyond_right"}},
          {"gondola::msg::PivotTelemetry.mode", {"velocity", "torque"}},
          {"gondola::msg::ElevationStatus.state",
           {"off", "powering", "releasing_brake", "servoing", "holding", "aborted", "braking", "encoder_fault", "held"}}};
}

void reply(mg_connection* conn, int code, const json& body) {
  const std::string text = body.dump();
  mg_printf(conn,
            "HTTP/1.1 %d %s\r\nContent-Type: application/json\r\nContent-Length: %zu\r\nCache-Control: no-store\r\n"
            "Connection: close\r\n\r\n",
            code, mg_get_response_code_text(conn, code), text.size());
  mg_write(conn, text.data(), text.size());
}

// The body of a POST, or an error text.
bool read_body(mg_connection* conn, std::string& body, std::string& error) {
  const mg_request_info* info = mg_get_request_info(conn);
  if (std::strcmp(info->request_method, "POST") != 0) {
    error = "use POST";
    return false;
  }
  if (info->content_length > static_cast<long long>(kMaxBodyBytes)) {
    error = "the body is larger than 64 KiB";
    return false;
  }
  char buf[4096];
  for (;;) {
    const int n = mg_read(conn, buf, sizeof buf);
    if (n <= 0) break;
    body.append(buf, static_cast<std::size_t>(n));
    if (body.size() > kMaxBodyBytes) {
      error = "the body is larger than 64 KiB";
      return false;
    }
  }
  return true;
}
}  // namespace

struct Station::Impl {
  explicit Impl(StationOptions o)
      : options(std::move(o)),
        model(options.limits_file.empty() ? std::map<std::string, Limit>{} : read_limits(options.limits_file)),
        desk(options.domain, options.deployment, options.command_log, options.on_command),
        feed(options.domain, "gondola ground", ground_reads, [this](const std::string& topic, const std::string& why) {
          std::lock_guard<std::mutex> lock(mutex);
          skipped.emplace_back(topic + ": " + why);
        }) {
    if (!std::filesystem::exists(options.web_root + "/index.html"))
      throw std::runtime_error("no page at " + options.web_root + "/index.html (the build makes it: ground/web; or --web-root DIR)");
    hello = {{"type", "hello"}, {"commanding", !options.token.empty()}, {"enums", enums_json()},
             {"limits", model.limits_json()}, {"commands", desk.forms()}};
    // The server first: if its port is taken, no thread has started that the throw would orphan.
    start_server();
    feed_thread = std::thread([this] { feed_loop(); });
    push_thread = std::thread([this] { push_loop(); });
  }

  ~Impl() {
    stopping = true;
    if (server) mg_stop(server);
    if (push_thread.joinable()) push_thread.join();
    if (feed_thread.joinable()) feed_thread.join();
  }

  void start_server() {
    const std::string root = options.web_root;
    const char* server_options[] = {"listening_ports", options.listen.c_str(), "document_root", root.c_str(),
                                    "num_threads",     "8",                    "enable_directory_listing", "no",
                                    nullptr};
    mg_callbacks callbacks{};
    server = mg_start(&callbacks, this, server_options);
    if (!server)
      throw std::runtime_error("cannot serve on " + options.listen +
                               " (in use by another process? another --listen ADDR:PORT would do)");
    mg_set_request_handler(server, "/api/state", &Impl::on_state, this);
    mg_set_request_handler(server, "/api/command", &Impl::on_command, this);
    mg_set_request_handler(server, "/api/alarms/ack", &Impl::on_ack, this);
    mg_set_websocket_handler(server, "/ws", nullptr, &Impl::on_ws_ready, &Impl::on_ws_data, &Impl::on_ws_close, this);
  }

  // The feed's thread: samples into the model and the next batch, nothing else (the pushes and
  // the HTTP answers happen on other threads, so a slow browser never delays what is taken).
  void feed_loop() {
    while (!stopping) {
      feed.poll(
          [this](const dds::FlatSample& s) {
            if (options.on_sample) options.on_sample(s);
            std::lock_guard<std::mutex> lock(mutex);
            ++samples;
            model.add(s);
            auto [it, fresh] = batches.try_emplace(s.layout->topic);
            if (fresh) {  // a topic's first sample: its layout goes to every page first
              layouts.push_back(s.layout);
              new_layouts.push_back(s.layout);
            }
            Batch& b = it->second;
            b.t.push_back(static_cast<double>(s.arrival_utc_ns) * 1e-9);
            b.numbers.push_back(s.numbers);
            b.texts.push_back(s.texts);
          },
          0.05);
    }
  }

  // The model brought up to now (ages, lost processes); under `mutex`.
  void refresh_model(const std::vector<std::string>& discovered) { model.refresh(monotonic_ns(), utc_now_s(), discovered); }

  json status_now() {
    const std::vector<std::string> discovered = feed.processes();
    std::lock_guard<std::mutex> lock(mutex);
    refresh_model(discovered);
    return model.status_json(monotonic_ns(), utc_now_s());
  }

  void push_loop() {
    int64_t next_status = monotonic_ns();
    while (!stopping) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(kSamplesEveryNs));
      std::vector<json> out;
      {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto* l : new_layouts) out.push_back(layout_json(*l));
        new_layouts.clear();
        for (auto& [topic, b] : batches) {
          if (b.t.empty()) continue;
          out.push_back({{"type", "samples"}, {"topic", topic}, {"t", std::move(b.t)},
                         {"numbers", std::move(b.numbers)}, {"texts", std::move(b.texts)}});
          b = Batch{};
        }
        for (const EventEntry& e : model.take_events()) out.push_back(event_json(e));
      }
      for (json& entry : desk.take_log()) out.push_back({{"type", "command"}, {"entry", std::move(entry)}});
      // Every 0.5 s, and at once when a process or an alarm changed (a process restarted within
      // a second is lost for less than a status period).
      const std::vector<std::string> discovered = feed.processes();
      bool due = monotonic_ns() >= next_status;
      {
        std::lock_guard<std::mutex> lock(mutex);
        refresh_model(discovered);
        due = due || model.changes() != pushed_changes;
        pushed_changes = model.changes();
        if (due) out.push_back(model.status_json(monotonic_ns(), utc_now_s()));
      }
      if (due) next_status = monotonic_ns() + kStatusEveryNs;
      broadcast(out);
    }
  }

  void broadcast(const std::vector<json>& messages) {
    std::vector<std::string> texts;
    for (const json& m : messages) texts.push_back(m.dump(-1, ' ', false, json::error_handler_t::replace));
    std::lock_guard<std::mutex> lock(clients_mutex);
    for (mg_connection* c : clients)
      for (const std::string& t : texts) mg_websocket_write(c, MG_WEBSOCKET_OPCODE_TEXT, t.data(), t.size());
  }

  json state_json() {
    json status = status_now();
    json all_layouts = json::array();
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (const auto* l : layouts) all_layouts.push_back(layout_json(*l));
    }
    return {{"hello", hello}, {"layouts", all_layouts}, {"status", status}};
  }

  bool authorised(mg_connection* conn) {
    const char* given = mg_get_header(conn, "X-Gondola-Token");
    if (options.token.empty()) {
      reply(conn, 403, {{"error", "this ground station is read-only (started without a token)"}});
      return false;
    }
    if (!given || options.token != given) {
      reply(conn, 403, {{"error", "commanding needs the token gondola ground printed at start (header X-Gondola-Token)"}});
      return false;
    }
    return true;
  }

  static Impl& self(void* data) { return *static_cast<Impl*>(data); }

  static int on_state(mg_connection* conn, void* data) {
    reply(conn, 200, self(data).state_json());
    return 1;
  }

  // The JSON body of an operator's POST, or false once it has been answered (400 or 403).
  bool operator_request(mg_connection* conn, json& request) {
    std::string body, error;
    if (!read_body(conn, body, error)) {
      reply(conn, 400, {{"error", error}});
      return false;
    }
    if (!authorised(conn)) return false;
    request = json::parse(body, nullptr, false);
    if (request.is_discarded()) {
      reply(conn, 400, {{"error", "the body is not JSON"}});
      return false;
    }
    return true;
  }

  static int on_command(mg_connection* conn, void* data) {
    Impl& s = self(data);
    json command;
    if (!s.operator_request(conn, command)) return 1;
    try {
      reply(conn, 200, s.desk.execute(command, mg_get_request_info(conn)->remote_addr));
    } catch (const BadCommand& e) {
      reply(conn, 400, {{"error", e.what()}});
    }
    return 1;
  }

  static int on_ack(mg_connection* conn, void* data) {
    Impl& s = self(data);
    json request;
    if (!s.operator_request(conn, request)) return 1;
    std::lock_guard<std::mutex> lock(s.mutex);
    if (request.is_object() && request.value("all", false)) {
      s.model.acknowledge_all();
    } else if (!request.is_object() || !request.contains("id") || !request["id"].is_number_unsigned()) {
      reply(conn, 400, {{"error", "expected {\"id\": N} or {\"all\": true}"}});
      return 1;
    } else if (!s.model.acknowledge(request["id"].get<uint64_t>())) {
      reply(conn, 404, {{"error", "no alarm " + request["id"].dump()}});
      return 1;
    }
    reply(conn, 200, {{"acknowledged", true}});
    return 1;
  }

  static void on_ws_ready(mg_connection* conn, void* data) {
    Impl& s = self(data);
    const json state = s.state_json();
    std::vector<std::string> first = {state["hello"].dump()};
    for (const json& l : state["layouts"]) first.push_back(l.dump());
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      for (const EventEntry& e : s.model.event_history()) first.push_back(event_json(e).dump(-1, ' ', false, json::error_handler_t::replace));
    }
    first.push_back(state["status"].dump(-1, ' ', false, json::error_handler_t::replace));
    std::lock_guard<std::mutex> lock(s.clients_mutex);
    for (const std::string& t : first) mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_TEXT, t.data(), t.size());
    s.clients.insert(conn);
  }

  static int on_ws_data(mg_connection*, int, char*, std::size_t, void*) { return 1; }  // the page only listens

  static void on_ws_close(const mg_connection* conn, void* data) {
    Impl& s = self(data);
    std::lock_guard<std::mutex> lock(s.clients_mutex);
    s.clients.erase(const_cast<mg_connection*>(conn));
  }

  StationOptions options;
  mutable std::mutex mutex;  // the model, the batches and the layouts
  GroundModel model;
  CommandDesk desk;
  dds::TelemetryFeed feed;
  json hello;
  std::map<std::string, Batch> batches;
  std::vector<const dds::TopicLayout*> layouts, new_layouts;
  std::vector<std::string> skipped;
  uint64_t samples = 0;
  uint64_t pushed_changes = 0;  // the model's changes() when the last status went out
  std::mutex clients_mutex;
  std::set<mg_connection*> clients;
  std::atomic<bool> stopping{false};
  mg_context* server = nullptr;
  std::thread feed_thread, push_thread;
};

Station::Station(StationOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Station::~Station() = default;

std::string Station::progress_line() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::size_t clients = 0;
  {
    std::lock_guard<std::mutex> c(impl_->clients_mutex);
    clients = impl_->clients.size();
  }
  std::size_t stale = 0;
  const int64_t now = monotonic_ns();
  for (const auto& [name, t] : impl_->model.topics()) stale += impl_->model.stale(t, now) ? 1 : 0;
  std::size_t lost = 0;
  for (const auto& [name, p] : impl_->model.processes()) lost += p.lost ? 1 : 0;
  char line[256];
  std::snprintf(line, sizeof line, "ground: %zu topics (%zu stale), %zu processes (%zu lost), %llu samples, %zu pages open, %zu alarms",
                impl_->model.topics().size(), stale, impl_->model.processes().size(), lost,
                static_cast<unsigned long long>(impl_->samples), clients, impl_->model.alarms().size());
  std::string out = line;
  for (const auto& s : impl_->skipped) out += "\n  skipped " + s;
  impl_->skipped.clear();
  return out;
}

}  // namespace gondola::ground
