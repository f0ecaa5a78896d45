#pragma once
// Puts landmarks read from a file onto the specimen's surface: each position is replaced by the
// exact closest surface point (triangle + barycentric), and the distance it moved is reported.
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/landmarks/landmark_set.h"

namespace ms {

struct ProjectLandmarksOptions {
  // A landmark that moves farther than this fraction of the mesh's bounding-box diagonal gets a
  // warning (it was probably digitized on another mesh or in another coordinate system).
  // Default 1% of the diagonal: ~1.5 mm on a 15 cm braincase, far above digitizing noise on the surface.
  double warnRelativeDistance = 0.01;
};

struct LandmarkProjectionReport {
  std::string name;
  bool missing = false;
  double distance = 0.0;          // |file position - surface point|
  double relativeDistance = 0.0;  // distance / bounding-box diagonal
  bool warning = false;           // relativeDistance > warnRelativeDistance
};

struct LandmarkProjectionResult {
  LandmarkSet landmarks;                         // template order
  std::vector<LandmarkProjectionReport> reports; // template order
  std::vector<std::string> warnings;             // one readable sentence per warned landmark
  double maxDistance = 0.0;                      // over present landmarks
};

// Names in `positions` must belong to the template (else InvalidInputError naming them and `context`);
// template names absent from `positions` or marked missing there are missing in the result.
LandmarkProjectionResult projectLandmarks(const TriangleMesh& mesh, const LandmarkList& positions,
                                          const LandmarkTemplate& landmarkTemplate,
                                          const ProjectLandmarksOptions& options = {},
                                          const std::string& context = "landmarks", const Progress& progress = {});

}  // namespace ms
