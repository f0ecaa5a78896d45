// writeShapeAnalysisOutputs: CSV and PLY files of the shape analysis, each written atomically.
#include <charconv>
#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include "core/analysis/shape_analysis.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

// Shortest decimal text that reads back to the same double.
void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw InvalidInputError("Cannot format a number for CSV output.");
  out.append(buffer, end);
}

// RFC 4180: quote a field that holds a comma, quote or line break; double the quotes inside.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

TriangleMesh surface(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  return TriangleMesh{positions, triangles};
}

void createFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the folder: " + ec.message() + ".");
}

void writeVariance(const std::filesystem::path& path, const PcaResult& pca) {
  std::string text = "component,eigenvalue,percent,cumulative_percent\n";
  for (int c = 0; c < pca.componentCount(); ++c) {
    text += std::to_string(c + 1) + ",";
    appendNumber(text, pca.eigenvalues[c]);
    text += ',';
    appendNumber(text, pca.percent[c]);
    text += ',';
    appendNumber(text, pca.cumulativePercent[c]);
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}

void writeScores(const std::filesystem::path& path, const ShapeAnalysisResult& result) {
  std::string text = "id,group";
  for (int c = 0; c < result.pca.componentCount(); ++c) text += ",PC" + std::to_string(c + 1);
  text += '\n';
  for (std::size_t i = 0; i < result.ids.size(); ++i) {
    text += csvField(result.ids[i]) + "," + csvField(result.groups[i]);
    for (int c = 0; c < result.pca.componentCount(); ++c) {
      text += ',';
      appendNumber(text, result.pca.scores(static_cast<Eigen::Index>(i), c));
    }
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}

void writeSemilandmarks(const std::filesystem::path& path, const ShapeAnalysisResult& result) {
  const std::size_t points = result.procrustes.mean.size();
  writeFileAtomically(path, [&](std::ostream& out) {
    std::string line = "id";
    for (std::size_t k = 1; k <= points; ++k) {
      const std::string index = std::to_string(k);
      line += ",x" + index + ",y" + index + ",z" + index;
    }
    line += '\n';
    out << line;
    for (std::size_t i = 0; i < result.ids.size(); ++i) {
      line = csvField(result.ids[i]);
      for (const Vec3& p : result.procrustes.aligned[i]) {
        for (int axis = 0; axis < 3; ++axis) {
          line += ',';
          appendNumber(line, p[axis]);
        }
      }
      line += '\n';
      out << line;
    }
  });
}

void writeAlignedLandmarks(const std::filesystem::path& path, const ShapeAnalysisResult& result) {
  std::string text = "id";
  for (const std::string& name : result.landmarkNames) {
    for (const char* axis : {"_x", "_y", "_z"}) text += "," + csvField(name + axis);
  }
  text += '\n';
  for (std::size_t i = 0; i < result.ids.size(); ++i) {
    text += csvField(result.ids[i]);
    for (std::size_t l = 0; l < result.landmarkNames.size(); ++l) {
      const bool present = i < result.alignedLandmarks.size() && l < result.alignedLandmarks[i].size() &&
                           result.alignedLandmarks[i][l].has_value();
      for (int axis = 0; axis < 3; ++axis) {
        text += ',';
        if (present) {
          appendNumber(text, (*result.alignedLandmarks[i][l])[axis]);
        } else {
          text += "NA";  // R's missing value
        }
      }
    }
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}

void writeComparison(const std::filesystem::path& dir, const ShapeAnalysisResult& result, const GroupComparison& comparison,
                     const std::string& fromStem, const std::string& toStem) {
  const MeanShape* to = nullptr;
  const MeanShape* from = nullptr;
  for (const MeanShape& mean : result.groupMeans) {
    if (mean.group == comparison.to) to = &mean;
    if (mean.group == comparison.from) from = &mean;
  }
  if (to == nullptr || from == nullptr) throw InvalidInputError("The comparison names a group without a mean shape.");
  const SurfaceComparison& fields = comparison.fields;
  VertexAttributes attributes;
  attributes.scalars.push_back({"normal_displacement", fields.normalDisplacement});
  // Tangential components as separate scalars so the properties keep the documented order.
  for (int axis = 0; axis < 3; ++axis) {
    ScalarField component{std::string("tangential_") + "xyz"[axis], {}};
    component.values.reserve(fields.tangentialDisplacement.size());
    for (const Vec3& t : fields.tangentialDisplacement) component.values.push_back(t[axis]);
    attributes.scalars.push_back(std::move(component));
  }
  attributes.scalars.push_back({"log_area_ratio", fields.logAreaRatio});
  const std::string stem = fromStem + "_to_" + toStem;
  writePly(dir / (stem + ".ply"), surface(to->positions, result.triangles), attributes);
  writePly(dir / (stem + "_tps.ply"), surface(comparison.tpsWarped, result.triangles));
}

}  // namespace

std::string groupFileStem(const std::string& group) {
  std::string stem = group;
  for (char& c : stem) {
    const bool safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    if (!safe) c = '_';
  }
  if (stem.empty() || stem == "." || stem == "..") stem = "_" + stem;
  return stem;
}

void writeShapeAnalysisOutputs(const std::filesystem::path& dir, const ShapeAnalysisInput& input,
                               const ShapeAnalysisResult& result, int threads) {
  if (result.ids.size() != input.specimenCount() || result.procrustes.aligned.size() != result.ids.size()) {
    throw InvalidInputError("writeShapeAnalysisOutputs: the result does not belong to this input (" +
                            std::to_string(result.ids.size()) + " analysed specimens, " +
                            std::to_string(input.specimenCount()) + " in the input).");
  }
  // File names first: refuse collisions before anything is written.
  std::set<std::string> stems = {"all"};
  for (const MeanShape& mean : result.groupMeans) {
    if (!stems.insert(groupFileStem(mean.group)).second) {
      throw InvalidInputError("Group '" + mean.group + "' would be written as means/" + groupFileStem(mean.group) +
                              ".ply, which another group (or the grand mean 'all') already uses; rename the group.");
    }
  }
  createFolder(dir / "pca");
  createFolder(dir / "means");
  if (result.comparison) createFolder(dir / "compare");
  // Independent files, written on `threads` (the biggest, semilandmarks.csv, first): same bytes.
  std::vector<std::function<void()>> files;
  files.emplace_back([&] { writeSemilandmarks(dir / "semilandmarks.csv", result); });
  files.emplace_back([&] {
    writeVariance(dir / "pca" / "variance.csv", result.pca);
    writeScores(dir / "pca" / "scores.csv", result);
    writeAlignedLandmarks(dir / "landmarks_aligned.csv", result);
  });
  for (const PcShape& shape : result.pcShapes) {
    const std::string name = "PC" + std::to_string(shape.component + 1);
    files.emplace_back([&, name] { writePly(dir / "pca" / (name + "_plus.ply"), surface(shape.plus, result.triangles)); });
    files.emplace_back([&, name] { writePly(dir / "pca" / (name + "_minus.ply"), surface(shape.minus, result.triangles)); });
  }
  for (const MeanShape& mean : result.groupMeans) {
    files.emplace_back([&] {
      writePly(dir / "means" / (groupFileStem(mean.group) + ".ply"), surface(mean.positions, result.triangles));
    });
  }
  files.emplace_back([&] { writePly(dir / "means" / "all.ply", surface(result.grandMean.positions, result.triangles)); });
  if (result.comparison) {
    files.emplace_back([&] {
      writeComparison(dir / "compare", result, *result.comparison, groupFileStem(result.comparison->from),
                      groupFileStem(result.comparison->to));
    });
  }
  parallelFor(static_cast<std::int64_t>(files.size()), threads, [&](std::int64_t k) { files[k](); }, 1);
}

}  // namespace ms
