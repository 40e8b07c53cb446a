#pragma once

#include <dds/dds.h>

#include <concepts>
#include <cstdint>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace mba::net {

// Reading and filling the string and sequence members of generated
// messages. Memory comes from Cyclone's allocator, and sequences are marked
// as owning it (_release), so that dds_sample_free (net::Sample) frees it.

// A string member: frees what it held, copies `text`.
void assign(char*& field, std::string_view text);
// A string member as text; a null member (never filled) reads as empty.
[[nodiscard]] inline std::string_view text(const char* field) {
  return field ? std::string_view{field} : std::string_view{};
}

// A generated dds_sequence_<type>: {_maximum, _length, _buffer, _release}.
template <class S>
concept DdsSequence = requires(S s) {
  { s._maximum } -> std::convertible_to<std::uint32_t>;
  { s._length } -> std::convertible_to<std::uint32_t>;
  s._buffer;
  { s._release } -> std::convertible_to<bool>;
};

template <DdsSequence S>
using SequenceElement = std::remove_pointer_t<decltype(S::_buffer)>;

// Frees a sequence's elements (strings) and buffer, leaving it empty.
template <DdsSequence S>
void clear(S& seq) {
  if (seq._release) {
    if constexpr (std::is_same_v<SequenceElement<S>, char*>) {
      const std::uint32_t n = seq._maximum > seq._length ? seq._maximum : seq._length;
      for (std::uint32_t i = 0; i < n; ++i) dds_free(seq._buffer[i]);
    }
    dds_free(seq._buffer);
  }
  seq = S{};
}

// Replaces a sequence's contents by `values`: numbers converted to the
// element type, or (for a sequence of strings) anything a string_view takes.
template <DdsSequence S, std::ranges::sized_range R>
void assign(S& seq, const R& values) {
  using E = SequenceElement<S>;
  clear(seq);
  const auto n = static_cast<std::uint32_t>(std::ranges::size(values));
  if (n == 0) return;
  seq._buffer = static_cast<E*>(dds_alloc(n * sizeof(E)));  // zeroed: safe to free midway
  seq._maximum = seq._length = n;
  seq._release = true;
  std::uint32_t i = 0;
  for (const auto& v : values) {
    if constexpr (std::is_same_v<E, char*>)
      assign(seq._buffer[i++], std::string_view{v});
    else
      seq._buffer[i++] = static_cast<E>(v);
  }
}

// A sequence's elements, without copying.
template <DdsSequence S>
[[nodiscard]] std::span<const SequenceElement<S>> elements(const S& seq) {
  if (seq._buffer == nullptr) return {};
  return {seq._buffer, seq._length};
}

// A sequence of strings as text, copied.
template <DdsSequence S>
requires std::is_same_v < SequenceElement<S>,
char* > [[nodiscard]] std::vector<std::string> strings(const S& seq) {
  std::vector<std::string> out;
  for (const char* s : elements(seq)) out.emplace_back(text(s));
  return out;
}

}  // namespace mba::net
