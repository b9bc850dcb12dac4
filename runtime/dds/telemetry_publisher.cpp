// TelemetryPublisher (telemetry_feed.hpp): flat samples back onto DDS with their own types, each
// member set by the dotted path the feed flattened it under ("header.seq", "links[3]").
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

#include "runtime/dds/discovery.hpp"
#include "runtime/dds/dynamic_flat.hpp"
#include "runtime/dds/dynamic_json.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"
#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::dds {

using ftypes::DynamicData;
using ftypes::DynamicType_ptr;
using ftypes::MemberId;
using ftypes::TypeKind;

namespace {

// How to reach one member from the sample: the ids to loan through, then the id to set.
struct MemberPath {
  std::vector<MemberId> through;
  MemberId last = 0;
  TypeKind kind = ftypes::TK_NONE;  // of the member set; a text's is TK_ARRAY (of char) or TK_STRING8
  uint32_t text_capacity = 0;       // a char array's length
};

// "a.b[3]" -> {"a", "b", "[3]"}
std::vector<std::string> path_parts(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    const std::size_t end = path[i] == '[' ? path.find(']', i) + 1 : path.find_first_of(".[", i);
    const std::size_t stop = end == 0 || end == std::string::npos ? path.size() : end;  // 0: npos + 1
    parts.push_back(path.substr(i, stop - i));
    i = stop;
  }
  return parts;
}

MemberPath resolve_path(const DynamicType_ptr& root, const std::string& type_name, const std::string& path, bool text) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("member " + path + " of the layout is not in " + type_name + " as this build has it: " +
                              why);
  };
  MemberPath out;
  DynamicType_ptr type = resolved(root);
  const auto parts = path_parts(path);
  if (parts.empty()) throw fail("an empty path");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    MemberId id = 0;
    DynamicType_ptr next;
    if (part.front() == '[') {
      if (!type || type->get_kind() != ftypes::TK_ARRAY) throw fail(part + " indexes something that is not an array");
      char* end = nullptr;
      const unsigned long index = std::strtoul(part.c_str() + 1, &end, 10);
      if (*end != ']' || index >= type->get_descriptor()->get_total_bounds())
        throw fail(part + " is beyond the array's " + std::to_string(type->get_descriptor()->get_total_bounds()) +
                   " elements");
      id = static_cast<MemberId>(index);
      next = resolved(type->get_descriptor()->get_element_type());
    } else {
      if (!type || type->get_kind() != ftypes::TK_STRUCTURE) throw fail(part + " is a member of something not a struct");
      std::map<std::string, ftypes::DynamicTypeMember*> members;
      type->get_all_members_by_name(members);
      const auto it = members.find(part);
      if (it == members.end()) throw fail("no member " + part);
      id = it->second->get_id();
      next = resolved(it->second->get_descriptor()->get_type());
    }
    if (i + 1 < parts.size()) {
      out.through.push_back(id);
    } else {
      out.last = id;
    }
    type = next;
  }
  out.kind = type ? type->get_kind() : ftypes::TK_NONE;
  if (text) {
    const bool char_array = out.kind == ftypes::TK_ARRAY &&
                            resolved(type->get_descriptor()->get_element_type())->get_kind() == ftypes::TK_CHAR8;
    if (!char_array && out.kind != ftypes::TK_STRING8) throw fail("a text of the layout but not a char array there");
    if (char_array) out.text_capacity = type->get_descriptor()->get_total_bounds();
  } else if (out.kind == ftypes::TK_STRUCTURE || out.kind == ftypes::TK_ARRAY || out.kind == ftypes::TK_SEQUENCE ||
             out.kind == ftypes::TK_NONE) {
    throw fail("a number of the layout but not a number there");
  }
  return out;
}

// A double as the integer type of a member, saturating (a NaN as 0) rather than undefined.
template <class T>
T integer_from(double x) {
  if (std::isnan(x)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (x <= lo) return std::numeric_limits<T>::lowest();
  if (x >= hi) return std::numeric_limits<T>::max();
  return static_cast<T>(std::round(x));
}

void set_number(DynamicData& d, MemberId id, TypeKind kind, double x) {
  switch (kind) {
    case ftypes::TK_BOOLEAN: d.set_bool_value(x != 0, id); return;
    case ftypes::TK_BYTE: d.set_byte_value(integer_from<uint8_t>(x), id); return;
    case ftypes::TK_CHAR8: d.set_char8_value(static_cast<char>(integer_from<int8_t>(x)), id); return;
    case ftypes::TK_INT16: d.set_int16_value(integer_from<int16_t>(x), id); return;
    case ftypes::TK_UINT16: d.set_uint16_value(integer_from<uint16_t>(x), id); return;
    case ftypes::TK_INT32: d.set_int32_value(integer_from<int32_t>(x), id); return;
    case ftypes::TK_UINT32: d.set_uint32_value(integer_from<uint32_t>(x), id); return;
    case ftypes::TK_INT64: d.set_int64_value(integer_from<int64_t>(x), id); return;
    case ftypes::TK_UINT64: d.set_uint64_value(integer_from<uint64_t>(x), id); return;
    case ftypes::TK_ENUM: d.set_enum_value(integer_from<uint32_t>(x), id); return;
    case ftypes::TK_FLOAT32: d.set_float32_value(static_cast<float>(x), id); return;
    case ftypes::TK_FLOAT64: d.set_float64_value(x, id); return;
    case ftypes::TK_FLOAT128: d.set_float128_value(static_cast<long double>(x), id); return;
    default: return;  // resolve_path admitted only the kinds above
  }
}

void set_text(DynamicData& d, const MemberPath& p, const std::string& text) {
  if (p.kind == ftypes::TK_STRING8) {
    d.set_string_value(text, p.last);
    return;
  }
  DynamicData* chars = d.loan_value(p.last);
  if (!chars) return;
  for (uint32_t i = 0; i < p.text_capacity; ++i) chars->set_char8_value(i < text.size() ? text[i] : '\0', i);
  d.return_loaned_value(chars);
}

// Loans its way down `p.through` from `root`, calls `set` on the innermost, returns the loans.
template <class Set>
void at_member(DynamicData& root, const MemberPath& p, Set set) {
  std::vector<DynamicData*> loans;
  DynamicData* current = &root;
  for (MemberId id : p.through) {
    DynamicData* inner = current->loan_value(id);
    if (!inner) break;
    loans.push_back(inner);
    current = inner;
  }
  if (loans.size() == p.through.size()) set(*current);
  for (std::size_t i = loans.size(); i-- > 0;) (i == 0 ? root : *loans[i - 1]).return_loaned_value(loans[i]);
}

}  // namespace

struct TelemetryPublisher::Impl {
  struct Topic {
    DynamicType_ptr type;
    fdds::DataWriter* writer = nullptr;
    DynamicData* data = nullptr;
    std::vector<MemberPath> numbers, texts;
  };

  Impl(const Domain& domain, const std::string& name) : participant(domain, name, "", nullptr, true, kGroundToolLeaseS) {
    register_type_objects();
  }
  ~Impl() {
    participant.raw()->delete_contained_entities();  // the writers first, then the samples they wrote from
    for (auto& [name, t] : topics) ftypes::DynamicDataFactory::get_instance()->delete_data(t.data);
  }

  Participant participant;
  std::map<std::string, Topic> topics;
};

TelemetryPublisher::TelemetryPublisher(const Domain& domain, const std::string& participant_name)
    : impl_(std::make_unique<Impl>(domain, participant_name)) {}

TelemetryPublisher::~TelemetryPublisher() = default;

void TelemetryPublisher::declare(const TopicLayout& layout) {
  if (impl_->topics.count(layout.topic)) return;
  Impl::Topic t;
  t.type = dynamic_type_of(layout.type);
  if (!t.type)
    throw std::runtime_error("topic " + layout.topic + " carries " + layout.type +
                             ", which this build of gondola has no TypeObject for (built from other idl/?)");
  for (const auto& n : layout.numbers) t.numbers.push_back(resolve_path(t.type, layout.type, n, false));
  for (const auto& n : layout.texts) t.texts.push_back(resolve_path(t.type, layout.type, n, true));
  auto* pubsub = new ftypes::DynamicPubSubType(t.type);
  fdds::TypeSupport ts(pubsub);
  // As the generated types (glue.cpp): legacy TypeObject only, no XTypes TypeInformation.
  ts->auto_fill_type_information(false);
  ts->auto_fill_type_object(true);
  t.writer = impl_->participant.writer(layout.topic, ts, layout.reliable);
  t.data = ftypes::DynamicDataFactory::get_instance()->create_data(t.type);
  impl_->topics.emplace(layout.topic, std::move(t));
}

void TelemetryPublisher::publish(const std::string& topic, const std::vector<double>& numbers,
                                 const std::vector<std::string>& texts) {
  const auto it = impl_->topics.find(topic);
  if (it == impl_->topics.end()) throw std::logic_error("publish on " + topic + ", which was never declared");
  Impl::Topic& t = it->second;
  if (numbers.size() != t.numbers.size() || texts.size() != t.texts.size())
    throw std::invalid_argument("a sample of " + topic + " with " + std::to_string(numbers.size()) + " numbers and " +
                                std::to_string(texts.size()) + " texts; its layout has " +
                                std::to_string(t.numbers.size()) + " and " + std::to_string(t.texts.size()));
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    const MemberPath& p = t.numbers[i];
    at_member(*t.data, p, [&](DynamicData& d) { set_number(d, p.last, p.kind, numbers[i]); });
  }
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const MemberPath& p = t.texts[i];
    at_member(*t.data, p, [&](DynamicData& d) { set_text(d, p, texts[i]); });
  }
  t.writer->write(t.data);
}

int TelemetryPublisher::matched_readers(const std::string& topic) const {
  const auto it = impl_->topics.find(topic);
  if (it == impl_->topics.end()) return 0;
  fdds::PublicationMatchedStatus s;
  it->second.writer->get_publication_matched_status(s);
  return s.current_count;
}

}  // namespace gondola::dds
