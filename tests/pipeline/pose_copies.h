#pragma once
// Test helper: one mesh given several times under different similarity transforms (landmarks moved
// with it) must give the same remesh after similarity alignment.
#include <Eigen/Geometry>
#include <filesystem>

#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/project/project.h"

namespace ms {

// Least-squares similarity (scale, rotation, translation) of `from` onto `to` (Umeyama 1991).
inline std::vector<Vec3> similarityAligned(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) a.col(i) = from[i], b.col(i) = to[i];
  const Eigen::Matrix4d t = Eigen::umeyama(a, b, true);
  std::vector<Vec3> out;
  for (const Vec3& p : from) out.push_back(t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>());
  return out;
}

// Replaces the project's specimens by three posed copies of `mesh` (files under `root`), runs the
// pipeline into root/out and returns max_i |aligned_i - reference_i| / bounding-box diagonal.
inline double poseCopiesWorstRelativeDifference(Project project, const TriangleMesh& mesh, const LandmarkList& landmarks,
                                                const std::filesystem::path& root) {
  project.specimens.clear();
  const std::vector<Eigen::Affine3d> poses = {
      Eigen::Affine3d::Identity(),
      Eigen::Translation3d(10, -3, 2) * Eigen::AngleAxisd(1.1, Vec3(1, 2, 3).normalized()) * Eigen::Scaling(2.5),
      Eigen::Translation3d(-0.5, 7, 1) * Eigen::AngleAxisd(-2.3, Vec3(-1, 0, 1).normalized()) * Eigen::Scaling(0.3)};
  for (size_t k = 0; k < poses.size(); ++k) {
    TriangleMesh moved = mesh;
    for (Vec3& v : moved.vertices) v = poses[k] * v;
    LandmarkList movedLandmarks = landmarks;
    for (NamedLandmark& l : movedLandmarks)
      if (l.position) l.position = poses[k] * *l.position;
    const std::string id = "pose" + std::to_string(k);
    SpecimenEntry entry{id, root / (id + ".ply"), "A", root / (id + ".csv")};
    writePly(entry.mesh, moved);
    writeLandmarksCsv(entry.landmarks, movedLandmarks);
    project.specimens.push_back(entry);
  }
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  const std::vector<Vec3>& reference = run.specimens[0].remesh.vertices;
  const double diagonal = boundingBox(run.specimens[0].remesh).diagonal();
  double worst = 0.0;
  for (size_t k = 1; k < poses.size(); ++k) {
    const std::vector<Vec3> aligned = similarityAligned(run.specimens[k].remesh.vertices, reference);
    for (size_t i = 0; i < aligned.size(); ++i) worst = std::max(worst, (aligned[i] - reference[i]).norm() / diagonal);
  }
  return worst;
}

}  // namespace ms
