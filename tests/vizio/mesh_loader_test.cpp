// viz/io: VTP and legacy VTK written with VTK here and read back through ms::viz::loadMesh;
// non-polydata and broken files raise typed errors and VTK prints nothing.
#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/mesh/triangle_mesh.h"
#include "viz/io/mesh_loader.h"

namespace {

class VizIo : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test-tmp" / "vizio" /
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path folder_;
};

const double kCoordinates[6][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.1, 0.2, 1.0 / 3.0}, {2, 0, 1e-17}};

// Points with awkward doubles; one triangle, one quad, one strip of 3 triangles, a line and a vertex.
vtkNew<vtkPolyData> mixedPolyData(bool withPolygons = true) {
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : kCoordinates) points->InsertNextPoint(p);
  data->SetPoints(points);
  vtkNew<vtkCellArray> polys, strips, lines, verts;
  if (withPolygons) {
    const vtkIdType triangle[3] = {0, 1, 4};
    const vtkIdType quad[4] = {0, 1, 2, 3};
    polys->InsertNextCell(3, triangle);
    polys->InsertNextCell(4, quad);
    const vtkIdType strip[5] = {0, 1, 3, 2, 5};
    strips->InsertNextCell(5, strip);
  }
  const vtkIdType line[2] = {0, 5};
  const vtkIdType vertex[1] = {4};
  lines->InsertNextCell(2, line);
  verts->InsertNextCell(1, vertex);
  data->SetPolys(polys);
  data->SetStrips(strips);
  data->SetLines(lines);
  data->SetVerts(verts);
  return data;
}

void expectMixedMesh(const ms::TriangleMesh& mesh, const ms::MeshReadInfo& info) {
  ASSERT_EQ(mesh.vertexCount(), 6);
  for (int i = 0; i < 6; ++i) {
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(mesh.vertices[i][axis], kCoordinates[i][axis]) << i;
  }
  ASSERT_EQ(mesh.triangleCount(), 1 + 2 + 3);  // triangle, quad as two, strip of five points as three
  EXPECT_EQ(mesh.triangles[0], (ms::Triangle{0, 1, 4}));
  // The quad covers the unit square: its two triangles sum to area 1 whatever the diagonal.
  EXPECT_DOUBLE_EQ(ms::triangleArea(mesh, 1) + ms::triangleArea(mesh, 2), 1.0);
  for (const ms::Triangle& t : mesh.triangles) {
    for (int c : t) EXPECT_TRUE(c >= 0 && c < 6);
  }
  EXPECT_EQ(info.triangulatedPolygons, 1);
  std::string notes;
  for (const std::string& note : info.notes) notes += note + "\n";
  EXPECT_NE(notes.find("Ignored 1 line cells"), std::string::npos) << notes;
  EXPECT_NE(notes.find("Ignored 1 vertex cells"), std::string::npos) << notes;
  EXPECT_NE(notes.find("1 triangle strips"), std::string::npos) << notes;
}

TEST_F(VizIo, VtpInEveryDataModeReadsBack) {
  for (int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended}) {
    SCOPED_TRACE(mode);
    const auto path = folder_ / ("mixed" + std::to_string(mode) + ".vtp");
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mixedPolyData());
    writer->SetDataMode(mode);
    writer->SetFileName(path.string().c_str());
    ASSERT_EQ(writer->Write(), 1);
    ms::MeshReadInfo info;
    expectMixedMesh(ms::viz::loadMesh(path, &info), info);
    EXPECT_EQ(info.encoding, "vtp");
  }
}

TEST_F(VizIo, LegacyVtkAsciiAndBinaryReadBack) {
  for (int type : {VTK_ASCII, VTK_BINARY}) {
    SCOPED_TRACE(type);
    const auto path = folder_ / ("mixed" + std::to_string(type) + ".VTK");
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetInputData(mixedPolyData());
    writer->SetFileType(type);
    writer->SetFileName(path.string().c_str());
    ASSERT_EQ(writer->Write(), 1);
    ms::MeshReadInfo info;
    const ms::TriangleMesh mesh = ms::viz::loadMesh(path, &info);
    if (type == VTK_BINARY) {
      expectMixedMesh(mesh, info);
    } else {
      // ASCII legacy files hold decimal text with about 11 significant digits.
      ASSERT_EQ(mesh.triangleCount(), 6);
      EXPECT_EQ(info.triangulatedPolygons, 1);
      for (int i = 0; i < 6; ++i) {
        for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(mesh.vertices[i][axis], kCoordinates[i][axis], 1e-10);
      }
    }
  }
}

TEST_F(VizIo, NonPolyDataAndBrokenFilesGiveTypedErrorsAndPrintNothing) {
  const auto grid = folder_ / "grid.vtk";
  {
    vtkNew<vtkUnstructuredGrid> data;
    vtkNew<vtkPoints> points;
    for (const auto& p : kCoordinates) points->InsertNextPoint(p);
    data->SetPoints(points);
    const vtkIdType tetra[4] = {0, 1, 2, 4};
    data->InsertNextCell(VTK_TETRA, 4, tetra);
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(grid.string().c_str());
    ASSERT_EQ(writer->Write(), 1);
  }
  const auto vtp = folder_ / "good.vtp";
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mixedPolyData());
    writer->SetFileName(vtp.string().c_str());
    ASSERT_EQ(writer->Write(), 1);
  }
  const std::string good = ms::readWholeFile(vtp);
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(folder_ / name, std::ios::binary) << bytes;
    return folder_ / name;
  };
  const auto linesOnly = folder_ / "lines.vtp";
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mixedPolyData(false));
    writer->SetFileName(linesOnly.string().c_str());
    ASSERT_EQ(writer->Write(), 1);
  }
  struct Case {
    std::filesystem::path path;
    std::string fragment;
  };
  const Case cases[] = {
      {grid, "UNSTRUCTURED_GRID"},
      {write("truncated.vtp", good.substr(0, good.size() / 2)), "truncated.vtp"},
      {write("garbage.vtp", "this is not XML at all\n"), "not a VTK XML PolyData"},
      {write("garbage.vtk", "# vtk DataFile Version 3.0\nnothing\nASCII\nDATASET POLYDATA\nPOINTS 9999 float\n1 2\n"), "garbage.vtk"},
      {write("nonsense.vtk", "hello\n"), "not a readable legacy VTK"},
      {write("empty.vtp", ""), "empty"},
      {linesOnly, "no polygons"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path.string());
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    try {
      ms::viz::loadMesh(c.path);
      ADD_FAILURE() << "expected a ParseError";
    } catch (const ms::ParseError& error) {
      EXPECT_NE(std::string(error.what()).find(c.fragment), std::string::npos) << error.what();
      EXPECT_EQ(error.file(), c.path);
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "VTK must not print";
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << "VTK must not print";
  }
  EXPECT_THROW(ms::viz::loadMesh(folder_ / "missing.vtp"), ms::FileError);
}

TEST_F(VizIo, OtherFormatsDelegateToTheCoreReaders) {
  ms::TriangleMesh mesh;
  for (const auto& p : kCoordinates) mesh.vertices.emplace_back(p[0], p[1], p[2]);
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 5, 2}};
  const auto path = folder_ / "mesh.ply";
  ms::writePly(path, mesh);
  const ms::MeshLoader loader = ms::viz::anyFormatLoader();
  for (const ms::TriangleMesh& back : {ms::viz::loadMesh(path), loader(path)}) {
    ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
    EXPECT_EQ(back.triangles, mesh.triangles);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) EXPECT_EQ(back.vertices[i], mesh.vertices[i]);
  }
  EXPECT_THROW(ms::viz::loadMesh(folder_ / "mesh.unknown"), ms::FileError);
}

}  // namespace
