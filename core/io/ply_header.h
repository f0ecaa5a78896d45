#pragma once
// Internal: the PLY header model shared by the PLY reader and writer (see paulbourke.net/dataformats/ply).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ms::io_detail {

enum class PlyType : unsigned char { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFileEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

int plyTypeSize(PlyType type);
bool plyTypeIsIntegral(PlyType type);
// Both name families: char/int8, uchar/uint8, ..., float/float32, double/float64.
bool plyTypeFromName(std::string_view name, PlyType& type);
const char* plyEncodingName(PlyFileEncoding encoding);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // of the value, or of the list items
  bool isList = false;
  PlyType countType = PlyType::UInt8;  // lists only
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
  int headerLine = 0;
};

struct PlyHeader {
  PlyFileEncoding encoding = PlyFileEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;  // first byte after the end_header line
  int dataFirstLine = 0;       // line number of that byte (ASCII messages)
  int comments = 0;            // comment and obj_info lines
  int unknownLines = 0;        // header lines with an unknown keyword, skipped
  int firstUnknownLine = 0;
};

// Throws ParseError (location "header, line N") for anything malformed.
PlyHeader parsePlyHeader(std::string_view bytes, const std::string& sourceName);

}  // namespace ms::io_detail
