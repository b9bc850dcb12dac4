#include "runtime/dds/dynamic_flat.hpp"

#include <map>

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

namespace gondola::dds {

using ftypes::DynamicData;
using ftypes::DynamicType_ptr;
using ftypes::MemberId;
using ftypes::TypeKind;

DynamicType_ptr resolved(DynamicType_ptr type) {
  while (type && type->get_kind() == ftypes::TK_ALIAS && type->get_descriptor()->get_base_type())
    type = type->get_descriptor()->get_base_type();
  return type;
}

namespace {

bool is_char_array(const DynamicType_ptr& type) {
  if (type->get_kind() != ftypes::TK_ARRAY) return false;
  const DynamicType_ptr element = resolved(type->get_descriptor()->get_element_type());
  return element && element->get_kind() == ftypes::TK_CHAR8;
}

// One walk for both the layout (data null: names only) and the values (names not built), so the
// two can never disagree on the order.
struct Walk {
  std::vector<std::string>* number_names = nullptr;
  std::vector<std::string>* text_names = nullptr;
  std::vector<double>* numbers = nullptr;
  std::vector<std::string>* texts = nullptr;
  std::size_t n = 0, t = 0;

  void number(const std::string& path, double v) {
    if (number_names) number_names->push_back(path);
    if (numbers) {
      if (n >= numbers->size()) numbers->resize(n + 1);
      (*numbers)[n] = v;
    }
    ++n;
  }
  void text(const std::string& path, std::string v) {
    if (text_names) text_names->push_back(path);
    if (texts) {
      if (t >= texts->size()) texts->resize(t + 1);
      (*texts)[t] = std::move(v);
    }
    ++t;
  }
  std::string join(const std::string& prefix, const std::string& name) const {
    if (!number_names) return {};
    return prefix.empty() ? name : prefix + "." + name;
  }
  std::string index(const std::string& prefix, uint32_t i) const {
    if (!number_names) return {};
    return prefix + "[" + std::to_string(i) + "]";
  }

  void structure(DynamicData* data, const DynamicType_ptr& type, const std::string& prefix) {
    std::map<MemberId, ftypes::DynamicTypeMember*> members;
    type->get_all_members(members);  // ordered by id: IDL order
    for (const auto& [id, member] : members)
      value(data, id, member->get_descriptor()->get_type(), join(prefix, member->get_name()));
  }

  void value(DynamicData* data, MemberId id, const DynamicType_ptr& declared, const std::string& path) {
    const DynamicType_ptr type = resolved(declared);
    if (!type) return;
    const TypeKind kind = type->get_kind();
    if (kind == ftypes::TK_STRUCTURE || kind == ftypes::TK_ARRAY) {
      DynamicData* inner = data ? data->loan_value(id) : nullptr;
      if (kind == ftypes::TK_STRUCTURE) {
        structure(inner, type, path);
      } else if (is_char_array(type)) {
        std::string s;
        if (inner) {
          const uint32_t count = inner->get_item_count();
          for (uint32_t i = 0; i < count; ++i) {
            char c = 0;
            inner->get_char8_value(c, i);
            if (c == '\0') break;
            s += c;
          }
        }
        text(path, std::move(s));
      } else {
        const DynamicType_ptr element = type->get_descriptor()->get_element_type();
        const uint32_t count = type->get_descriptor()->get_total_bounds();
        for (uint32_t i = 0; i < count; ++i) value(inner, i, element, index(path, i));
      }
      if (inner) data->return_loaned_value(inner);
      return;
    }
    if (kind == ftypes::TK_STRING8) {
      std::string s;
      if (data) data->get_string_value(s, id);
      text(path, std::move(s));
      return;
    }
    double v = 0;
    if (data && !scalar(*data, id, kind, v)) return;
    if (!data && !is_scalar(kind)) return;
    number(path, v);
  }

  static bool is_scalar(TypeKind kind) {
    DynamicData* none = nullptr;
    double ignored = 0;
    return scalar_of(none, 0, kind, ignored);
  }
  static bool scalar(DynamicData& data, MemberId id, TypeKind kind, double& v) { return scalar_of(&data, id, kind, v); }

  // Reads a scalar member as a double; false for a kind that is not one (a sequence, a union).
  static bool scalar_of(DynamicData* data, MemberId id, TypeKind kind, double& v) {
    switch (kind) {
#define GONDOLA_FLAT_CASE(TK, T, getter) \
  case ftypes::TK: {                     \
    T x{};                               \
    if (data) data->getter(x, id);       \
    v = static_cast<double>(x);          \
    return true;                         \
  }
      GONDOLA_FLAT_CASE(TK_BOOLEAN, bool, get_bool_value)
      GONDOLA_FLAT_CASE(TK_BYTE, ftypes::octet, get_byte_value)
      GONDOLA_FLAT_CASE(TK_CHAR8, char, get_char8_value)
      GONDOLA_FLAT_CASE(TK_INT16, int16_t, get_int16_value)
      GONDOLA_FLAT_CASE(TK_UINT16, uint16_t, get_uint16_value)
      GONDOLA_FLAT_CASE(TK_INT32, int32_t, get_int32_value)
      GONDOLA_FLAT_CASE(TK_UINT32, uint32_t, get_uint32_value)
      GONDOLA_FLAT_CASE(TK_INT64, int64_t, get_int64_value)
      GONDOLA_FLAT_CASE(TK_UINT64, uint64_t, get_uint64_value)
      GONDOLA_FLAT_CASE(TK_ENUM, uint32_t, get_enum_value)
      GONDOLA_FLAT_CASE(TK_FLOAT32, float, get_float32_value)
      GONDOLA_FLAT_CASE(TK_FLOAT64, double, get_float64_value)
      GONDOLA_FLAT_CASE(TK_FLOAT128, long double, get_float128_value)
#undef GONDOLA_FLAT_CASE
      default:
        return false;
    }
  }
};

}  // namespace

void flat_layout(const DynamicType_ptr& type, std::vector<std::string>& numbers, std::vector<std::string>& texts) {
  numbers.clear();
  texts.clear();
  Walk w;
  w.number_names = &numbers;
  w.text_names = &texts;
  w.structure(nullptr, resolved(type), "");
}

void flat_values(DynamicData& data, const DynamicType_ptr& type, std::vector<double>& numbers,
                 std::vector<std::string>& texts) {
  Walk w;
  w.numbers = &numbers;
  w.texts = &texts;
  w.structure(&data, resolved(type), "");
  numbers.resize(w.n);
  texts.resize(w.t);
}

}  // namespace gondola::dds
