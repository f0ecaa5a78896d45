// The GUI's document without a display: template edits keep every specimen's points with their
// landmark and undo exactly; save writes the landmark files and the project; a recovery file
// gives back the very same surface points.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <filesystem>

#include "app/gui/project_document.h"
#include "app/gui/recovery.h"
#include "app/gui/specimen_loading.h"
#include "app/gui/template_panel.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/mesh/icosphere.h"

namespace {

namespace fs = std::filesystem;
using ms::gui::AnnotatedPoint;
using ms::gui::PointState;

ms::gui::Specimen ball(const std::string& id, const fs::path& folder) {
  ms::gui::Specimen s;
  s.id = id;
  s.meshPath = folder / (id + ".ply");
  s.mesh = std::make_shared<const ms::TriangleMesh>(ms::makeIcosphere(2));
  ms::writePly(s.meshPath, *s.mesh);
  return s;
}

ms::Project threeLandmarkProject() {
  ms::Project p;
  p.landmarks.insert(0, "a", "first", true);
  p.landmarks.insert(1, "b");
  p.landmarks.insert(2, "c", "third");
  return p;
}

TEST(ProjectDocument, TemplateRemovalDropsThePointsAndUndoBringsThemBack) {
  const QTemporaryDir dir;
  ms::gui::ProjectDocument document;
  std::vector<ms::gui::Specimen> specimens{ball("s1", dir.path().toStdString()), ball("s2", dir.path().toStdString())};
  document.reset(threeLandmarkProject(), std::move(specimens));
  const AnnotatedPoint b = ms::gui::pointOnSurface(*document.specimens().specimen(0).mesh, {5, Eigen::Vector3d(0.2, 0.3, 0.5)});
  const AnnotatedPoint c = ms::gui::pointOnSurface(*document.specimens().specimen(0).mesh, {9, Eigen::Vector3d(0.6, 0.3, 0.1)});
  document.editPoint(0, 1, {}, b, "place b");
  document.editPoint(0, 2, {}, c, "place c");
  EXPECT_EQ(ms::gui::specimensWithPoint(document, 1), QStringList{"s1"});

  ms::LandmarkTemplate t = document.landmarkTemplate();
  t.erase(1);
  document.editTemplate(t, ms::gui::pointsAfterErase(document, 1), "remove b");
  EXPECT_EQ(document.landmarkTemplate().names, (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(document.points(0)[1], c);  // c kept its point
  EXPECT_EQ(document.landmarkTemplate().description(1), "third");
  document.undoStack().undo();
  EXPECT_EQ(document.landmarkTemplate().size(), 3);
  EXPECT_EQ(document.points(0)[1], b);
  EXPECT_EQ(document.points(0)[2], c);

  t = document.landmarkTemplate();
  t.move(2, 0);
  document.editTemplate(t, ms::gui::pointsAfterMove(document, 2, 0), "move c first");
  EXPECT_EQ(document.landmarkTemplate().names, (std::vector<std::string>{"c", "a", "b"}));
  EXPECT_EQ(document.points(0)[0], c);
  EXPECT_EQ(document.points(0)[2], b);
  EXPECT_EQ(document.points(1)[0].state, PointState::Missing);
}

TEST(ProjectDocument, SaveWritesChangedLandmarkFilesAndTheProject) {
  const QTemporaryDir dir;
  const fs::path folder = dir.path().toStdString();
  ms::gui::ProjectDocument document;
  document.reset(threeLandmarkProject(), {});
  document.addSpecimens({ball("s1", folder), ball("s1", folder)}, "add");  // the second gets a distinct id
  ASSERT_EQ(document.specimens().count(), 2);
  EXPECT_EQ(document.specimens().specimen(1).id, "s1_2");
  const AnnotatedPoint placed = ms::gui::pointOnSurface(*document.specimens().specimen(0).mesh, {7, Eigen::Vector3d(0.1, 0.2, 0.7)});
  AnnotatedPoint proposed = ms::gui::pointOnSurface(*document.specimens().specimen(0).mesh, {8, Eigen::Vector3d(0.3, 0.3, 0.4)});
  proposed.state = PointState::Proposed;
  document.editPoint(0, 0, {}, placed, "place");
  document.editPoint(0, 1, {}, proposed, "propose");
  EXPECT_TRUE(document.isModified());
  document.save(folder / "study.json");
  EXPECT_FALSE(document.isModified());
  const ms::Project saved = ms::loadProject(folder / "study.json");  // landmark files exist: it loads
  ASSERT_EQ(saved.specimens.size(), 2u);
  EXPECT_EQ(saved.specimens[0].landmarks, (folder / "landmarks" / "s1.csv").lexically_normal());
  EXPECT_EQ(saved.landmarks.description(0), "first");
  const ms::LandmarkList list = ms::readLandmarks(saved.specimens[0].landmarks);
  ASSERT_EQ(list.size(), 3u);
  ASSERT_TRUE(list[0].position);
  EXPECT_EQ(*list[0].position, placed.position);  // exact: shortest round-trip decimals
  EXPECT_FALSE(list[1].position);                 // a proposal is not a placed landmark
}

TEST(Recovery, GivesBackTheSameSurfacePointsAndStates) {
  const QTemporaryDir dir;
  const fs::path folder = dir.path().toStdString();
  ms::gui::ProjectDocument document;
  ms::Project project = threeLandmarkProject();
  project.file = folder / "p.json";
  project.landmarks.directions["anterior"] = "a";
  document.reset(project, {ball("s1", folder)});
  AnnotatedPoint p = ms::gui::pointOnSurface(*document.specimens().specimen(0).mesh, {11, Eigen::Vector3d(0.1, 0.2, 0.7)});
  p.surface.barycentric = Eigen::Vector3d(1.0 / 3.0, 0.1 + 1e-17, 2.0 / 3.0 - 0.1);
  document.editPoint(0, 2, {}, p, "place");
  AnnotatedPoint q = p;
  q.state = PointState::Proposed;
  document.editPoint(0, 0, {}, q, "propose");
  const QString file = dir.path() + "/r.recovery.json";
  ms::gui::writeRecovery(file, document);
  const ms::gui::Recovery r = ms::gui::readRecovery(file);
  EXPECT_EQ(r.project.file, project.file);
  EXPECT_EQ(r.project.landmarks.names, project.landmarks.names);
  EXPECT_EQ(r.project.landmarks.description(2), "third");
  EXPECT_EQ(r.project.landmarks.directions, project.landmarks.directions);
  ASSERT_EQ(r.specimens.size(), 1u);
  EXPECT_EQ(r.specimens[0].entry.mesh, folder / "s1.ply");
  ASSERT_EQ(r.specimens[0].points.size(), 3u);
  EXPECT_EQ(r.specimens[0].points[2].surface.triangle, 11);
  EXPECT_EQ(r.specimens[0].points[2].surface.barycentric, p.surface.barycentric);  // bit for bit
  EXPECT_EQ(r.specimens[0].points[2].state, PointState::Placed);
  EXPECT_EQ(r.specimens[0].points[0].state, PointState::Proposed);
  EXPECT_EQ(r.specimens[0].points[1].state, PointState::Missing);
  EXPECT_EQ(r.placedPoints, 2);
}

}  // namespace

namespace {

TEST(SpecimenLoading, VertexFieldsOfferedUnderColourByAreNotReportedAsIgnored) {
  const QTemporaryDir dir;
  const fs::path file = fs::path(dir.path().toStdString()) / "field.ply";
  const ms::TriangleMesh sphere = ms::makeIcosphere(2);
  ms::VertexAttributes attributes;
  ms::ScalarField height{"height", {}};
  for (const ms::Vec3& v : sphere.vertices) height.values.push_back(v.z());
  attributes.scalars.push_back(height);
  ms::writePly(file, sphere, attributes);
  const ms::gui::SpecimenLoadResult result = ms::gui::loadMeshSpecimens({file}, {});
  ASSERT_EQ(result.specimens.size(), 1u);
  const ms::gui::Specimen& s = result.specimens[0];
  ASSERT_EQ(s.scalars.size(), 1u);
  EXPECT_EQ(s.scalars[0].name, "height");
  for (const std::string& note : s.readInfo.notes) EXPECT_EQ(note.find("height"), std::string::npos) << note;
}

}  // namespace
