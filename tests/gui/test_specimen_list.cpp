// The specimen list behind the GUI: undoable add/remove keeps order and the very same data, and
// the check column says what the topology report says. No display needed.
#include <gtest/gtest.h>

#include <QUndoStack>
#include <memory>

#include "app/gui/specimen_commands.h"
#include "app/gui/specimen_model.h"
#include "core/mesh/icosphere.h"

namespace {

using ms::gui::Specimen;
using ms::gui::SpecimenModel;

Specimen specimen(const std::string& id) {
  Specimen s;
  s.id = id;
  s.meshPath = id + ".ply";
  s.mesh = std::make_shared<const ms::TriangleMesh>(ms::makeIcosphere(1));
  ms::TopologyReport report;
  report.validGenus0 = true;
  report.components = 1;
  report.genus = 0;
  s.report = report;
  return s;
}

std::vector<std::string> ids(const SpecimenModel& model) {
  std::vector<std::string> result;
  for (int i = 0; i < model.count(); ++i) result.push_back(model.specimen(i).id);
  return result;
}

TEST(SpecimenList, RemovingIsUndoneAtTheSameRowWithTheSameSurface) {
  SpecimenModel model;
  QUndoStack stack;
  stack.push(new ms::gui::AddSpecimensCommand(model, {specimen("a"), specimen("b"), specimen("c")}, "open"));
  ASSERT_EQ(ids(model), (std::vector<std::string>{"a", "b", "c"}));
  const ms::TriangleMesh* surfaceOfB = model.specimen(1).mesh.get();

  stack.push(new ms::gui::RemoveSpecimenCommand(model, 1));
  EXPECT_EQ(ids(model), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(stack.undoText().toStdString(), "Remove b");

  stack.undo();
  ASSERT_EQ(ids(model), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(model.specimen(1).mesh.get(), surfaceOfB);  // the same data back, not a reload

  stack.redo();
  EXPECT_EQ(ids(model), (std::vector<std::string>{"a", "c"}));
  stack.undo();
  stack.undo();  // undo the opening too
  EXPECT_EQ(model.count(), 0);
  stack.redo();
  EXPECT_EQ(ids(model), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(model.specimen(1).mesh.get(), surfaceOfB);
}

TEST(SpecimenList, CheckColumnSummarisesTheTopologyReport) {
  SpecimenModel model;
  Specimen valid = specimen("valid");
  Specimen split = specimen("split");
  split.report->validGenus0 = false;
  split.report->components = 3;
  split.report->problems = {"The surface has 3 connected components."};
  Specimen handle = specimen("handle");
  handle.report->validGenus0 = false;
  handle.report->genus = 2;
  Specimen unreadable = specimen("unreadable");
  unreadable.mesh.reset();
  unreadable.report.reset();
  unreadable.loadError = "unreadable.ply: line 3: bad vertex.";
  model.insert(0, {valid, split, handle, unreadable});

  auto check = [&model](int row) {
    return model.data(model.index(row, SpecimenModel::CheckColumn), Qt::DisplayRole).toString().toStdString();
  };
  EXPECT_EQ(check(0), "valid, genus 0");
  EXPECT_EQ(check(1), "3 components");
  EXPECT_EQ(check(2), "genus 2");
  EXPECT_EQ(check(3), "unreadable");
  const QString tip = model.data(model.index(1, SpecimenModel::IdColumn), Qt::ToolTipRole).toString();
  EXPECT_TRUE(tip.contains("3 connected components")) << tip.toStdString();
  EXPECT_TRUE(model.data(model.index(3, SpecimenModel::IdColumn), Qt::ToolTipRole).toString().contains("line 3"));
  EXPECT_EQ(model.data(model.index(0, SpecimenModel::VerticesColumn), Qt::DisplayRole).toString().remove(',').toInt(),
            ms::icosphereVertexCount(1));
}

TEST(SpecimenList, PreparedSurfaceReplacesAnInvalidSpecimenUndoably) {
  // "Prepare…" is offered only for a surface that was read, checked and failed the check.
  Specimen valid = specimen("valid");
  Specimen holed = specimen("holed");
  holed.report->validGenus0 = false;
  holed.report->boundaryEdges = 3;
  holed.report->boundaryLoops = 1;
  Specimen unchecked = specimen("unchecked");
  unchecked.report.reset();
  Specimen unreadable = specimen("unreadable");
  unreadable.mesh.reset();
  unreadable.report.reset();
  EXPECT_FALSE(ms::gui::needsPreparation(valid));
  EXPECT_TRUE(ms::gui::needsPreparation(holed));
  EXPECT_FALSE(ms::gui::needsPreparation(unchecked));
  EXPECT_FALSE(ms::gui::needsPreparation(unreadable));

  SpecimenModel model;
  QUndoStack stack;
  stack.push(new ms::gui::AddSpecimensCommand(model, {valid, holed}, "open"));
  const std::shared_ptr<const ms::TriangleMesh> original = model.specimen(1).mesh;
  const std::vector<ms::Vec3> originalVertices = original->vertices;
  const auto originalTriangles = original->triangles;
  int changedRows = 0;
  QObject::connect(&model, &QAbstractItemModel::dataChanged, [&changedRows](const QModelIndex& topLeft, const QModelIndex&) {
    EXPECT_EQ(topLeft.row(), 1);
    ++changedRows;
  });

  // What the reaction keeps: the specimen with the prepared surface, its report and the distances.
  Specimen prepared = model.specimen(1);
  prepared.mesh = std::make_shared<const ms::TriangleMesh>(ms::makeIcosphere(2));
  prepared.report->validGenus0 = true;
  prepared.report->boundaryEdges = 0;
  prepared.report->boundaryLoops = 0;
  prepared.scalars = {{"distance_to_original", std::vector<double>(prepared.mesh->vertices.size(), 0.25)}};
  const ms::TriangleMesh* preparedSurface = prepared.mesh.get();
  stack.push(new ms::gui::ReplaceSpecimenCommand(model, 1, prepared, "Prepare holed"));
  ASSERT_EQ(model.count(), 2);
  EXPECT_EQ(model.specimen(1).mesh.get(), preparedSurface);
  EXPECT_FALSE(ms::gui::needsPreparation(model.specimen(1)));
  EXPECT_EQ(ms::gui::checkSummary(model.specimen(1)), "valid, genus 0");
  EXPECT_EQ(stack.undoText().toStdString(), "Prepare holed");
  EXPECT_EQ(changedRows, 1);

  stack.undo();
  ASSERT_EQ(model.count(), 2);
  EXPECT_EQ(model.specimen(1).id, "holed");
  EXPECT_EQ(model.specimen(1).mesh, original);  // the very same surface back, not a copy
  EXPECT_EQ(model.specimen(1).mesh->vertices, originalVertices);
  EXPECT_EQ(model.specimen(1).mesh->triangles, originalTriangles);
  EXPECT_TRUE(model.specimen(1).scalars.empty());
  EXPECT_TRUE(ms::gui::needsPreparation(model.specimen(1)));
  EXPECT_EQ(model.specimen(0).id, "valid");
  EXPECT_EQ(changedRows, 2);

  stack.redo();
  EXPECT_EQ(model.specimen(1).mesh.get(), preparedSurface);
  ASSERT_EQ(model.specimen(1).scalars.size(), 1u);
  EXPECT_EQ(model.specimen(1).scalars.front().name, "distance_to_original");
}

}  // namespace
