#pragma once
// Where a surface and its grid sit in the figures (Specht et al. 2007, sec. 4, "canonical pose"):
// the mean surface's bilateral symmetry plane (fitted to the landmarks the template marks as
// midplane) becomes the xz-plane, the long axis inside it the x axis (towards the anterior landmark
// where the template names one), z = x × y (towards the superior landmark where named). Without
// midplane landmarks the principal axes of the vertices give x (longest), y, z (shortest).
// Axis signs not fixed by a named landmark stay closest to the data's own axes (no flip of a
// surface that is already in that pose, e.g. the bundled sample: +x anterior, +y left, +z superior).
//
// The grid: its poles on the y axis, its 0-meridian through (0, 0, 1), in that posed frame. The
// sphere image of a remesh is rotated into the surface's frame by the best rotation between the unit
// sphere positions and the centred surface directions (Kabsch), so grid frame = pose · that rotation.
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"
#include "core/results/results_folder.h"

namespace ms::viz {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // posed = rotation · (p − centre)
  Vec3 centre = Vec3::Zero();
  std::string basis;  // "midplane landmarks a, b, c" or "principal axes", for reports and legends
  Vec3 apply(const Vec3& p) const { return rotation * (p - centre); }
  std::vector<Vec3> apply(const std::vector<Vec3>& points) const;
  std::vector<Vec3> applyToVectors(const std::vector<Vec3>& vectors) const;  // rotation only
};

struct PoseOptions {
  std::vector<std::string> midplaneLandmarks;  // names; fewer than 3 present: principal axes
  std::string anteriorLandmark;                // optional: +x towards it
  std::string superiorLandmark;                // optional: +z towards it
};

// The canonical pose of `surface` (e.g. the grand mean) with its landmarks.
Pose canonicalPose(const std::vector<Vec3>& surface, const std::vector<LabelledPoint>& landmarks,
                   const PoseOptions& options = {});

// PoseOptions from a results folder's template (midplane flags, named directions).
PoseOptions poseOptions(const ResultsFolder& results);

// The rotation carrying unit sphere positions onto the directions of the centred surface vertices
// (least squares, det = +1). Throws InvalidInputError when the counts differ.
Eigen::Matrix3d sphereToSurfaceRotation(const std::vector<Vec3>& spherePositions, const std::vector<Vec3>& surface);

// The grid frame (sphere -> grid coordinates, see spherical_grid.h): pose.rotation · sphereToSurface,
// or, with a pole axis from two sphere points (e.g. two landmarks' consensus positions), y from
// `south` to `north` and the 0-meridian towards the posed +z as far as it is orthogonal.
Eigen::Matrix3d gridFrame(const Pose& pose, const Eigen::Matrix3d& sphereToSurface,
                          const std::optional<std::pair<Vec3, Vec3>>& poleAxisNorthSouth = std::nullopt);

// Camera presets in the posed frame.
enum class CameraPreset { Anterior, Posterior, Left, Right, Superior, Inferior };
struct CameraDirection {
  Vec3 direction;  // from the scene centre towards the camera
  Vec3 up;
};
CameraDirection cameraDirection(CameraPreset preset);
// Names as `render --camera` spells them (inline: the CLI parses them without loading VTK).
inline constexpr std::pair<CameraPreset, const char*> kCameraPresetNames[] = {
    {CameraPreset::Anterior, "anterior"}, {CameraPreset::Posterior, "posterior"}, {CameraPreset::Left, "left"},
    {CameraPreset::Right, "right"},       {CameraPreset::Superior, "superior"},   {CameraPreset::Inferior, "inferior"}};
inline std::optional<CameraPreset> cameraPresetFromName(const std::string& name) {
  for (const auto& [preset, text] : kCameraPresetNames) {
    if (name == text) return preset;
  }
  return std::nullopt;
}

}  // namespace ms::viz
