#include "type_layout.hpp"

// Cyclone's XTypes type objects; installed with its headers, not part of
// its stable API, and only needed here to check what goes on the wire.
// ddsi_xqos.h first: ddsi_typelib.h uses its types without including it.
#include <dds/ddsi/ddsi_xqos.h>
// (the rest after it)
#include <dds/ddsi/ddsi_typelib.h>
#include <dds/ddsi/ddsi_xt_impl.h>
#include <fmt/format.h>

#include <stdexcept>

#include "net/dds_error.hpp"
#include "net/entity.hpp"

namespace mba::net::test {
namespace {

// The type object an identifier names, freed when done.
class TypeObject {
 public:
  TypeObject(const Participant& participant, const DDS_XTypes_TypeIdentifier& id) {
    check(dds_get_typeobj(participant.handle(), reinterpret_cast<const dds_typeid_t*>(&id), 0, &object_),
          "resolving a type identifier");
  }
  TypeObject(const TypeObject&) = delete;
  TypeObject& operator=(const TypeObject&) = delete;
  ~TypeObject() { dds_free_typeobj(object_); }

  [[nodiscard]] const DDS_XTypes_CompleteStructType& complete_struct() const {
    const DDS_XTypes_TypeObject& x = object_->x;
    if (x._d != DDS_XTypes_EK_COMPLETE || x._u.complete._d != DDS_XTypes_TK_STRUCTURE)
      throw std::runtime_error("not a complete struct type object");
    return x._u.complete._u.struct_type;
  }

 private:
  dds_typeobj_t* object_ = nullptr;
};

std::string describe(const Participant& participant, const DDS_XTypes_TypeIdentifier& id) {
  switch (id._d) {
    case DDS_XTypes_TK_BOOLEAN: return "boolean";
    case DDS_XTypes_TK_BYTE: return "octet";
    case DDS_XTypes_TK_INT16: return "int16";
    case DDS_XTypes_TK_INT32: return "int32";
    case DDS_XTypes_TK_INT64: return "int64";
    case DDS_XTypes_TK_UINT16: return "uint16";
    case DDS_XTypes_TK_UINT32: return "uint32";
    case DDS_XTypes_TK_UINT64: return "uint64";
    case DDS_XTypes_TK_FLOAT32: return "float";
    case DDS_XTypes_TK_FLOAT64: return "double";
    case DDS_XTypes_TK_CHAR8: return "char";
    case DDS_XTypes_TI_STRING8_SMALL:
      return id._u.string_sdefn.bound == 0 ? "string" : fmt::format("string<{}>", id._u.string_sdefn.bound);
    case DDS_XTypes_TI_PLAIN_SEQUENCE_SMALL:
      return fmt::format("sequence<{}>", describe(participant, *id._u.seq_sdefn.element_identifier));
    case DDS_XTypes_TI_PLAIN_ARRAY_SMALL: {
      std::string dims;
      const auto& bounds = id._u.array_sdefn.array_bound_seq;
      for (std::uint32_t i = 0; i < bounds._length; ++i) dims += fmt::format("[{}]", bounds._buffer[i]);
      return describe(participant, *id._u.array_sdefn.element_identifier) + dims;
    }
    case DDS_XTypes_EK_COMPLETE: {
      const TypeObject nested{participant, id};
      return nested.complete_struct().header.detail.type_name;
    }
    default: return fmt::format("<type kind {}>", id._d);
  }
}

}  // namespace

TypeLayout type_layout(const Participant& participant, const dds_topic_descriptor_t& type) {
  const Entity topic{check(dds_create_topic(participant.handle(), &type, "rt/mba_type_layout_test", nullptr, nullptr),
                           "creating a topic")};
  dds_typeinfo_t* info = nullptr;
  check(dds_get_typeinfo(topic.get(), &info), "reading a topic's type information");
  TypeLayout layout;
  try {
    const auto* id = ddsi_typeinfo_complete_typeid(info);
    const TypeObject object{participant, id->x};
    const DDS_XTypes_CompleteStructType& s = object.complete_struct();
    layout.name = s.header.detail.type_name;
    layout.final = (s.struct_flags & DDS_XTypes_IS_FINAL) != 0;
    for (std::uint32_t i = 0; i < s.member_seq._length; ++i) {
      const DDS_XTypes_CompleteStructMember& m = s.member_seq._buffer[i];
      layout.members.push_back(fmt::format("{}: {}", m.detail.name, describe(participant, m.common.member_type_id)));
    }
  } catch (...) {
    dds_free_typeinfo(info);
    throw;
  }
  dds_free_typeinfo(info);
  return layout;
}

}  // namespace mba::net::test
