#include "core/io/ply_header.h"

#include <climits>

#include "core/common/errors.h"
#include "core/io/mesh_reading_support.h"

namespace ms::io_detail {

int plyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 8;
}

bool plyTypeIsIntegral(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

bool plyTypeFromName(std::string_view name, PlyType& type) {
  struct Entry {
    const char* classic;
    const char* sized;
    PlyType type;
  };
  static const Entry kTypes[] = {
      {"char", "int8", PlyType::Int8},       {"uchar", "uint8", PlyType::UInt8},
      {"short", "int16", PlyType::Int16},    {"ushort", "uint16", PlyType::UInt16},
      {"int", "int32", PlyType::Int32},      {"uint", "uint32", PlyType::UInt32},
      {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64},
  };
  for (const Entry& entry : kTypes) {
    if (name == entry.classic || name == entry.sized) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

const char* plyEncodingName(PlyFileEncoding encoding) {
  switch (encoding) {
    case PlyFileEncoding::Ascii: return "ascii";
    case PlyFileEncoding::BinaryLittleEndian: return "binary_little_endian";
    case PlyFileEncoding::BinaryBigEndian: return "binary_big_endian";
  }
  return "ascii";
}

PlyHeader parsePlyHeader(std::string_view bytes, const std::string& sourceName) {
  if (trim(bytes).empty()) throw ParseError(sourceName, "", "the file is empty.");
  LineReader lines(bytes);
  std::string_view line;
  auto fail = [&](const std::string& what) {
    throw ParseError(sourceName, "header, line " + std::to_string(lines.lineNumber()), what);
  };
  lines.next(line);
  if (trim(line) != "ply") fail("not a PLY file: the first line is " + quoteToken(trim(line)) + ", expected 'ply'.");

  PlyHeader header;
  bool haveFormat = false;
  bool ended = false;
  while (lines.next(line)) {
    Tokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "comment" || keyword == "obj_info") {
      ++header.comments;
      continue;
    }
    if (keyword == "format") {
      std::string_view name;
      if (haveFormat) fail("a second 'format' line.");
      if (!tokens.next(name)) fail("the 'format' line names no encoding.");
      if (name == "ascii") {
        header.encoding = PlyFileEncoding::Ascii;
      } else if (name == "binary_little_endian") {
        header.encoding = PlyFileEncoding::BinaryLittleEndian;
      } else if (name == "binary_big_endian") {
        header.encoding = PlyFileEncoding::BinaryBigEndian;
      } else {
        fail("unknown encoding " + quoteToken(name) + " (expected ascii, binary_little_endian or binary_big_endian).");
      }
      haveFormat = true;
      continue;
    }
    if (keyword == "element") {
      std::string_view name, countText;
      long long count = 0;
      if (!tokens.next(name) || !tokens.next(countText)) fail("an 'element' line needs a name and a count.");
      if (!parseInteger(countText, count) || count < 0) {
        fail("element " + quoteToken(name) + " has count " + quoteToken(countText) + ", which is not a non-negative integer.");
      }
      if (count > INT_MAX) {
        fail("element " + quoteToken(name) + " declares " + std::to_string(count) + " entries; at most " +
             std::to_string(INT_MAX) + " are supported.");
      }
      for (const PlyElement& other : header.elements) {
        if (other.name == name) fail("a second element named " + quoteToken(name) + ".");
      }
      header.elements.push_back(PlyElement{std::string(name), count, {}, lines.lineNumber()});
      continue;
    }
    if (keyword == "property") {
      if (header.elements.empty()) fail("a 'property' line before any 'element' line.");
      PlyProperty property;
      std::string_view typeName, name;
      if (!tokens.next(typeName)) fail("a 'property' line without a type.");
      if (typeName == "list") {
        std::string_view countTypeName;
        property.isList = true;
        if (!tokens.next(countTypeName) || !tokens.next(typeName)) fail("a list property needs a count type and an item type.");
        if (!plyTypeFromName(countTypeName, property.countType)) fail("unknown list count type " + quoteToken(countTypeName) + ".");
        if (!plyTypeIsIntegral(property.countType)) fail("the list count type " + quoteToken(countTypeName) + " is not an integer type.");
      }
      if (!plyTypeFromName(typeName, property.type)) fail("unknown property type " + quoteToken(typeName) + ".");
      if (!tokens.next(name)) fail("a property without a name.");
      property.name = std::string(name);
      PlyElement& element = header.elements.back();
      for (const PlyProperty& other : element.properties) {
        if (other.name == property.name) fail("element " + quoteToken(element.name) + " has two properties named " + quoteToken(name) + ".");
      }
      element.properties.push_back(property);
      continue;
    }
    // Some exporters write free text into the header (e.g. Blender 2.47 "Created by ..."): skip it.
    ++header.unknownLines;
    if (header.firstUnknownLine == 0) header.firstUnknownLine = lines.lineNumber();
  }
  if (!ended) throw ParseError(sourceName, "header", "the header has no 'end_header' line (truncated or not a PLY file).");
  if (!haveFormat) throw ParseError(sourceName, "header", "the header has no 'format' line.");
  header.dataOffset = lines.position();
  header.dataFirstLine = lines.lineNumber() + 1;
  return header;
}

}  // namespace ms::io_detail
