#pragma once
// Where a byte offset lies in a text, for error messages about text files (e.g. JSON syntax errors).
#include <cstddef>
#include <string>

namespace ms {

// "line L, column C" (both from 1) of byte offset `byte` in `text`.
std::string lineAndColumnOfByte(const std::string& text, std::size_t byte);

}  // namespace ms
