// morphosphere-cli check: the topology and validity report of each mesh file.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/vtk_formats.h"
#include "core/common/errors.h"
#include "core/topology/topology_check.h"
#include "core/topology/topology_problems.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli check [--json] [--self-intersections] FILE...\n"
    "\n"
    "Reports the topology of each mesh (PLY, OBJ, STL, OFF, VTP, VTK; STL corners are welded first)\n"
    "and whether it is one closed, manifold, outward-oriented genus-0 surface.\n"
    "  --json                one JSON array with an object per file\n"
    "  --self-intersections  also count faces that intersect other faces (slower)\n"
    "Exit status: 0 every file valid, 1 some file readable but not valid, 2 some file unreadable.\n";

using Json = nlohmann::ordered_json;

Json boxJson(const BoundingBox& box) {
  return Json{{"min", {box.min.x(), box.min.y(), box.min.z()}}, {"max", {box.max.x(), box.max.y(), box.max.z()}}};
}

Json reportJson(const std::string& file, const TopologyReport& r, const MeshReadInfo& info) {
  Json components = Json::array();
  for (const ComponentTopology& c : r.componentDetails) {
    components.push_back({{"vertices", c.vertices},
                          {"faces", c.faces},
                          {"edges", c.edges},
                          {"boundary_edges", c.boundaryEdges},
                          {"nonmanifold_edges", c.nonManifoldEdges},
                          {"nonmanifold_vertices", c.nonManifoldVertices},
                          {"closed", c.closed},
                          {"manifold", c.manifold},
                          {"orientable", c.orientable},
                          {"euler_characteristic", c.eulerCharacteristic},
                          {"genus", c.genus ? Json(*c.genus) : Json(nullptr)},
                          {"first_face", c.firstFace}});
  }
  Json j{{"file", file},
         {"vertices", r.vertices},
         {"faces", r.faces},
         {"edges", r.edges},
         {"boundary_edges", r.boundaryEdges},
         {"boundary_loops", r.boundaryLoops},
         {"nonmanifold_edges", r.nonManifoldEdges},
         {"nonmanifold_vertices", r.nonManifoldVertices},
         {"components", r.components},
         {"euler_characteristic", r.eulerCharacteristic},
         {"genus", r.genus ? Json(*r.genus) : Json(nullptr)},
         {"valid_genus0", r.validGenus0},
         {"degenerate_faces", r.degenerateFaces},
         {"duplicate_faces", r.duplicateFaces},
         {"unreferenced_vertices", r.unreferencedVertices},
         {"consistently_oriented", r.consistentlyOriented},
         {"inconsistent_edges", r.inconsistentEdges},
         {"faces_against_neighbours", r.facesAgainstNeighbours},
         {"orientable", r.orientable},
         {"outward_oriented", r.outwardOriented},
         {"area", r.area},
         {"signed_volume", r.signedVolume},
         {"bounding_box", boxJson(r.bounds)}};
  j["self_intersecting_faces"] = r.selfIntersectingFaces ? Json(*r.selfIntersectingFaces) : Json(nullptr);
  j["component_details"] = components;
  j["welded_vertices"] = info.weldedVertices;
  j["triangulated_polygons"] = info.triangulatedPolygons;
  j["read_notes"] = info.notes;
  j["problems"] = r.problems;
  return j;
}

std::string yesNo(bool b) { return b ? "yes" : "no"; }

void printReportText(const std::string& file, const TopologyReport& r, const MeshReadInfo& info, double readSeconds,
                     double checkSeconds) {
  std::printf("%s: %s  (read %.3f s, check %.3f s)\n", file.c_str(),
              r.validGenus0 ? "valid: one closed, manifold, genus-0 surface" : "NOT VALID", readSeconds, checkSeconds);
  std::printf("  vertices %s, faces %s, edges %s", formatCount(r.vertices).c_str(), formatCount(r.faces).c_str(),
              formatCount(r.edges).c_str());
  if (info.weldedVertices > 0) std::printf(" (STL: %s corners welded)", formatCount(info.weldedVertices).c_str());
  std::printf("\n  boundary edges %s in %s loops; non-manifold edges %s, vertices %s\n",
              formatCount(r.boundaryEdges).c_str(), formatCount(r.boundaryLoops).c_str(),
              formatCount(r.nonManifoldEdges).c_str(), formatCount(r.nonManifoldVertices).c_str());
  const std::string genus = r.genus ? std::to_string(*r.genus) : std::string("undefined");
  std::printf("  components %s, Euler characteristic %d, genus %s\n", formatCount(r.components).c_str(),
              r.eulerCharacteristic, genus.c_str());
  std::printf("  degenerate faces %s, duplicate faces %s, unreferenced vertices %s",
              formatCount(r.degenerateFaces).c_str(), formatCount(r.duplicateFaces).c_str(),
              formatCount(r.unreferencedVertices).c_str());
  if (r.selfIntersectingFaces) std::printf(", self-intersecting faces %s", formatCount(*r.selfIntersectingFaces).c_str());
  std::printf("\n  orientation: consistent %s, outward %s, orientable %s\n", yesNo(r.consistentlyOriented).c_str(),
              yesNo(r.outwardOriented).c_str(), yesNo(r.orientable).c_str());
  std::printf("  area %.6g, signed volume %.6g, bounding box [%.6g, %.6g, %.6g] to [%.6g, %.6g, %.6g]\n", r.area,
              r.signedVolume, r.bounds.min.x(), r.bounds.min.y(), r.bounds.min.z(), r.bounds.max.x(),
              r.bounds.max.y(), r.bounds.max.z());
  for (const std::string& note : info.notes) std::printf("  read note: %s\n", note.c_str());
  for (const std::string& problem : r.problems) std::printf("  problem: %s\n", problem.c_str());
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runCheck(const Args& args) {
  const Arguments arguments(args, {"--json", "--self-intersections", "--help"}, {});
  if (arguments.has("--help")) {
    std::printf("%s", kUsage);
    return kExitOk;
  }
  if (arguments.positional().empty()) throw UsageError("give at least one mesh file.");
  const bool json = arguments.has("--json");
  TopologyCheckOptions options;
  options.findSelfIntersections = arguments.has("--self-intersections");
  const Progress progress = stderrProgress(true);  // quiet: Ctrl-C still cancels

  int exitCode = kExitOk;
  Json results = Json::array();
  for (const std::string& file : arguments.positional()) {
    const auto start = std::chrono::steady_clock::now();
    MeshReadInfo info;
    TopologyReport report;
    double readSeconds = 0.0;
    try {
      const TriangleMesh mesh = formats::loadMesh(file, &info);
      readSeconds = secondsSince(start);
      const auto checkStart = std::chrono::steady_clock::now();
      report = checkTopology(mesh, options, progress);
      if (!json) printReportText(file, report, info, readSeconds, secondsSince(checkStart));
    } catch (const CancelledError&) {
      throw;
    } catch (const Error& e) {  // FileError, ParseError, InvalidInputError (bad indices)
      exitCode = kExitUsage;
      if (json) {
        results.push_back({{"file", file}, {"error", e.what()}});
      } else {
        std::printf("%s: cannot be read: %s\n", file.c_str(), e.what());
      }
      continue;
    }
    if (json) results.push_back(reportJson(file, report, info));
    if (!report.validGenus0 && exitCode == kExitOk) exitCode = kExitFailure;
  }
  if (json) std::printf("%s\n", results.dump(2).c_str());
  return exitCode;
}

}  // namespace ms::cli
