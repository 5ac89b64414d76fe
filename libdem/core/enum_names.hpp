#pragma once
// The names of an enum's values as configs and files write them, declared
// once per enum: the config schema's choice() reads the table (config.hpp),
// and name_of() gives a value's name back for messages and records.
#include <cstddef>
#include <string_view>

namespace dem {

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

// The name of `v` in `names` ("?" if it is not there).
template <class E, std::size_t N>
constexpr std::string_view name_of(const EnumName<E> (&names)[N], E v) {
  for (const EnumName<E>& n : names)
    if (n.value == v) return n.name;
  return "?";
}

} // namespace dem
