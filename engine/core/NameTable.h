#pragma once
#include <cstddef>
#include <string>

namespace td {

// An enum's spellings in options, scene files and statistics: one row per name. The first
// row of a value is its name; later rows are aliases the parser also accepts (an old name).
template <typename E>
struct NamedValue {
  E value;
  const char* name;
};

template <typename E, size_t N>
const char* nameIn(const NamedValue<E> (&table)[N], E value) {
  for (const auto& row : table)
    if (row.value == value) return row.name;
  return table[0].name;  // unreachable while every enumerator has a row (the parsers' tests)
}

template <typename E, size_t N>
bool parseIn(const NamedValue<E> (&table)[N], const std::string& name, E& out) {
  for (const auto& row : table)
    if (name == row.name) {
      out = row.value;
      return true;
    }
  return false;
}

}  // namespace td
