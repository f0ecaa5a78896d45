#include "core/topology/topology_problems.h"

#include <algorithm>
#include <cstdio>

namespace ms {

std::string formatCount(long count) {
  std::string digits = std::to_string(count < 0 ? -count : count);
  std::string grouped;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) grouped += ',';
    grouped += digits[i];
  }
  return count < 0 ? "-" + grouped : grouped;
}

std::string countOf(long count, const std::string& singular, const std::string& plural) {
  return formatCount(count) + " " + (count == 1 ? singular : plural);
}

std::vector<std::string> describeTopologyProblems(const TopologyReport& r) {
  std::vector<std::string> problems;
  if (r.faces == 0) problems.push_back("the mesh has no faces.");
  if (r.nonFiniteVertices > 0) {
    problems.push_back(countOf(r.nonFiniteVertices, "vertex has", "vertices have") +
                       " a coordinate that is not a finite number (NaN or infinity): the surface has no "
                       "defined shape there.");
  }
  if (r.components > 1) {
    int largest = 0;
    for (const ComponentTopology& c : r.componentDetails) largest = std::max(largest, c.faces);
    problems.push_back(formatCount(r.components) + " connected components (largest has " + formatCount(largest) +
                       " of " + formatCount(r.faces) + " faces); an analysable surface has one.");
  }
  if (r.boundaryEdges > 0) {
    problems.push_back(countOf(r.boundaryEdges, "boundary edge", "boundary edges") + " in " +
                       countOf(r.boundaryLoops, "hole", "holes") + ": the surface is not closed.");
  }
  if (r.nonManifoldEdges > 0) {
    problems.push_back(countOf(r.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
                       " (shared by more than two faces): the surface is not a manifold.");
  }
  if (r.nonManifoldVertices > 0) {
    problems.push_back(countOf(r.nonManifoldVertices, "non-manifold vertex", "non-manifold vertices") +
                       " where separate fans of faces touch: the surface is pinched there.");
  }
  if (!r.orientable) {
    problems.push_back("the surface is not orientable (like a Moebius strip): it has no consistent inside and outside.");
  }
  if (r.facesAgainstNeighbours > 0) {
    problems.push_back(countOf(r.facesAgainstNeighbours, "face is oriented against its neighbours",
                               "faces are oriented against their neighbours") +
                       " (" +
                       countOf(r.inconsistentEdges, "edge is run in the same direction by both of its faces",
                               "edges are run in the same direction by both of their faces") +
                       "); 'repair --orient' makes the orientation consistent.");
  }
  if (r.faces > 0 && r.boundaryEdges == 0 && r.nonManifoldEdges == 0 && r.orientable && r.consistentlyOriented &&
      !r.outwardOriented && r.nonFiniteVertices == 0) {
    char volume[64];
    std::snprintf(volume, sizeof volume, "%.4g", r.signedVolume);
    problems.push_back(std::string("the faces point inward (signed volume ") + volume +
                       " is not positive); 'repair --orient' turns them outward.");
  }
  if (r.coincidentVertices > 0 && (r.boundaryEdges > 0 || r.components > 1)) {
    problems.push_back(countOf(r.coincidentVertices, "vertex sits", "vertices sit") +
                       " exactly on another vertex with a separate index: the faces around them are not "
                       "joined there (an unwelded seam); welding coincident vertices may close the surface.");
  }
  if (r.genus && *r.genus > 0) {
    if (r.components == 1) {
      problems.push_back("genus " + std::to_string(*r.genus) + ": the surface has " +
                         countOf(*r.genus, "handle", "handles") + "; MorphoSphere needs genus 0.");
    } else {
      problems.push_back("the closed components have " + countOf(*r.genus, "handle", "handles") +
                         " in total; MorphoSphere needs genus 0.");
    }
  }
  if (r.degenerateFaces > 0) {
    problems.push_back(countOf(r.degenerateFaces, "degenerate face", "degenerate faces") +
                       " (zero area or a repeated vertex).");
  }
  if (r.duplicateFaces > 0) {
    problems.push_back(countOf(r.duplicateFaces, "duplicate face", "duplicate faces") +
                       " (the same three vertices as an earlier face).");
  }
  if (r.unreferencedVertices > 0) {
    problems.push_back(countOf(r.unreferencedVertices, "unreferenced vertex", "unreferenced vertices") +
                       " (used by no face).");
  }
  if (r.selfIntersectingFaces && *r.selfIntersectingFaces > 0) {
    problems.push_back(countOf(*r.selfIntersectingFaces, "face intersects", "faces intersect") +
                       " other faces: the surface passes through itself.");
  }
  return problems;
}

}  // namespace ms
