#include "core/topology/face_orientation.h"

#include <deque>

namespace ms {

FaceOrientation orientFaces(const TriangleMesh& mesh, const MeshEdges& edges) {
  const int faceCount = mesh.triangleCount();
  FaceOrientation result;
  result.flip.assign(static_cast<size_t>(faceCount), 0);
  result.patchOfFace.assign(static_cast<size_t>(faceCount), -1);

  for (int e = 0; e < edges.edgeCount(); ++e) {
    if (edges.faceCount(e) != 2) continue;
    const int s0 = edges.sides[edges.sideBegin[e]];
    const int s1 = edges.sides[edges.sideBegin[e] + 1];
    if (edges.runsForward(mesh, s0) == edges.runsForward(mesh, s1)) ++result.inconsistentEdges;
  }

  std::deque<int> queue;
  std::vector<int> members;
  for (int seed = 0; seed < faceCount; ++seed) {
    if (result.patchOfFace[seed] != -1 || edges.faceEdges[seed][0] < 0) continue;
    const int patch = result.patchCount++;
    bool orientable = true;
    bool closed = true;
    members.clear();
    result.patchOfFace[seed] = patch;
    queue.push_back(seed);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      members.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int e = edges.faceEdges[f][k];
        if (edges.faceCount(e) != 2) {
          closed = false;
          continue;
        }
        const int s0 = edges.sides[edges.sideBegin[e]];
        const int s1 = edges.sides[edges.sideBegin[e] + 1];
        const int mine = 3 * f + k;
        const int other = s0 == mine ? s1 : s0;
        const int g = other / 3;
        // Same direction over the edge means exactly one of the two faces must be flipped.
        const char sameDirection = edges.runsForward(mesh, mine) == edges.runsForward(mesh, other) ? 1 : 0;
        const char wanted = static_cast<char>(result.flip[f] ^ sameDirection);
        if (result.patchOfFace[g] == -1) {
          result.patchOfFace[g] = patch;
          result.flip[g] = wanted;
          queue.push_back(g);
        } else if (result.flip[g] != wanted) {
          orientable = false;  // an odd cycle of disagreements: a Moebius-like strip
        }
      }
    }
    int flipped = 0;
    for (int f : members) flipped += result.flip[f];
    const bool invert = orientable && 2 * flipped > static_cast<int>(members.size());
    for (int f : members) {
      if (!orientable) {
        result.flip[f] = 0;
      } else if (invert) {
        result.flip[f] = static_cast<char>(1 - result.flip[f]);
      }
    }
    result.patchOrientable.push_back(orientable ? 1 : 0);
    result.patchClosed.push_back(closed ? 1 : 0);
    result.patchFaces.push_back(static_cast<int>(members.size()));
  }
  return result;
}

}  // namespace ms
