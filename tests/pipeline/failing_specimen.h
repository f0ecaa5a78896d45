#pragma once
// Test helper: a valid specimen (closed genus-0 surface, every landmark on it) whose mapping fails.
// It is the mirror image of the project's first specimen (x -> -x, faces turned to stay outward,
// landmarks mirrored with it): no rotation brings its landmarks near the consensus of the others,
// and the landmark-matching map needed to reach it folds the sphere.
#include <filesystem>

#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/project/project.h"

namespace ms {

inline constexpr const char* kFailingSpecimenStage = "folds";

// Writes <dir>/mirrored.ply and <dir>/mirrored.csv; the entry's id is "mirrored", group "A".
inline SpecimenEntry addFailingSpecimen(const Project& project, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const SpecimenEntry& base = project.specimens.front();
  TriangleMesh mesh = readMesh(base.mesh);
  for (Vec3& v : mesh.vertices) v.x() = -v.x();
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  LandmarkList landmarks = readLandmarks(base.landmarks);
  for (NamedLandmark& l : landmarks)
    if (l.position) l.position->x() = -l.position->x();
  SpecimenEntry entry{"mirrored", dir / "mirrored.ply", "A", dir / "mirrored.csv"};
  writePly(entry.mesh, mesh);
  writeLandmarksCsv(entry.landmarks, landmarks);
  return entry;
}

}  // namespace ms
