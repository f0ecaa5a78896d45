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

}  // namespace
