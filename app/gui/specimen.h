#pragma once
// One specimen as the GUI holds it: where it came from, its surface, its check report.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/annotation/landmark_points.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_mesh.h"
#include "core/topology/topology_check.h"
#include "viz/render/scene_view.h"

namespace ms::gui {

// A surface made ready for the view away from its show (by the loading job, a worker thread, or
// kept from an earlier show), so that showing a large mesh leaves the window's thread only the
// upload and the frame. Taken by the show that uses it; of no use once `from` is no longer the
// specimen's mesh.
struct PreparedForView {
  std::weak_ptr<const TriangleMesh> from;
  std::optional<viz::PreparedSurface> surface;
};

struct Specimen {
  std::string id;
  std::string group;
  std::filesystem::path meshPath;
  std::shared_ptr<const TriangleMesh> mesh;  // null when it could not be read
  std::shared_ptr<PreparedForView> preparedForView;  // null: prepared when shown
  MeshReadInfo readInfo;
  std::optional<TopologyReport> report;
  std::vector<ScalarField> scalars;      // per-vertex fields stored in the mesh file (PLY properties)
  SpecimenPoints landmarks;              // one per template landmark, in template order
  std::filesystem::path landmarkPath;    // the specimen's landmark file (empty: none yet)
  bool landmarksModified = false;        // changed since loaded or saved: written by the next save
  std::vector<std::string> landmarkNotes;  // what loading the landmarks changed (e.g. projected far)
  std::string loadError;                 // why the mesh or its landmarks could not be read
};

// Short status for the list: "valid genus 0", "genus 2", "3 components", "unreadable", ...
std::string checkSummary(const Specimen& specimen);

// True when the specimen has a surface that was checked and failed (what "Prepare…" is for).
bool needsPreparation(const Specimen& specimen);

// How a field is coloured: signed fields (values on both sides of zero) with the diverging map,
// symmetric around zero; all others with the sequential map over their range.
viz::ScalarColoring coloringFor(const ScalarField& field);

}  // namespace ms::gui
