// End-to-end: the `morphosphere` executable opens a mesh given on the command line, renders it in
// its embedded 3D view and grabs the window (--screenshot). The grab must show the surface there.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"
#include "tests/render/require_display.h"
#include "viz/render/scene_view.h"

namespace {

namespace fs = std::filesystem;


struct RunResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

// environment: "NAME=value ..." assignments (and `-u NAME` removals) for env(1), or "".
RunResult runGui(const std::string& arguments, const std::string& environment = "") {
  const std::string command = (environment.empty() ? std::string() : "env " + environment + " ") + "'" +
                              MORPHOSPHERE_GUI_EXECUTABLE + "' " + arguments + " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// "screenshot PATH view X Y W H" as printed by --screenshot.
bool parseViewRect(const std::string& output, int& x, int& y, int& w, int& h) {
  const auto at = output.find(" view ");
  if (at == std::string::npos) return false;
  std::istringstream in(output.substr(at + 6));
  return static_cast<bool>(in >> x >> y >> w >> h);
}

// A --screenshot run: the grabbed window (RGB32) and where its 3D view lies in it.
struct Screenshot {
  RunResult run;
  QImage image;
  int x = 0, y = 0, w = 0, h = 0;
  std::string problem;  // empty when the run exited 0 and both the image and the view were read
};

Screenshot takeScreenshot(const std::string& options, const fs::path& shot, const fs::path& file,
                          const std::string& environment = "") {
  Screenshot s;
  s.run = runGui(options + " --screenshot '" + shot.string() + "' '" + file.string() + "'", environment);
  if (s.run.exitCode != 0) {
    s.problem = "exit code " + std::to_string(s.run.exitCode) + ":\n" + s.run.output;
  } else if (!parseViewRect(s.run.output, s.x, s.y, s.w, s.h)) {
    s.problem = "no view rectangle in the output:\n" + s.run.output;
  } else {
    s.image = QImage(QString::fromStdString(shot.string())).convertToFormat(QImage::Format_RGB32);
    if (s.image.isNull()) s.problem = "cannot read the screenshot " + shot.string();
  }
  return s;
}

fs::path scratchFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("morphosphere_test_gui_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(GuiScreenshot, ShowsTheOpenedSphereInsideThe3DView) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratchFolder("sphere");
  const fs::path mesh = folder / "icosphere.ply";
  ms::writePly(mesh, ms::makeIcosphere(3));
  const fs::path shot = folder / "window.png";

  const Screenshot screenshot = takeScreenshot("", shot, mesh);
  ASSERT_TRUE(screenshot.problem.empty()) << screenshot.problem;
  const QImage& image = screenshot.image;
  const int x = screenshot.x, y = screenshot.y, w = screenshot.w, h = screenshot.h;
  ASSERT_GE(w, 320);
  ASSERT_GE(h, 240);
  ASSERT_LE(x + w, image.width());
  ASSERT_LE(y + h, image.height());

  // The background is a cool (blue-grey) gradient; the surface is bone-coloured, i.e. warm.
  std::set<QRgb> colours;
  long warm = 0;
  long black = 0;
  int warmInMiddleRow = 0;
  for (int row = y; row < y + h; ++row) {
    for (int column = x; column < x + w; ++column) {
      const QColor c = image.pixelColor(column, row);
      colours.insert(image.pixel(column, row));
      const bool isWarm = c.red() > c.blue() + 12;
      if (isWarm) ++warm;
      if (isWarm && row == y + h / 2) ++warmInMiddleRow;
      if (c.red() + c.green() + c.blue() < 10) ++black;
    }
  }
  const double area = static_cast<double>(w) * h;
  EXPECT_GT(colours.size(), 200u) << "the 3D view looks uniform";
  EXPECT_LT(black, area / 100) << "the 3D view is (partly) black: nothing was rendered into the native window";
  const QColor centre = image.pixelColor(x + w / 2, y + h / 2);
  EXPECT_GT(centre.red(), centre.blue() + 12) << "the view centre does not show the surface";
  const QColor corner = image.pixelColor(x + 3, y + 3);
  EXPECT_LT(corner.red(), corner.blue()) << "the view corner does not show the background";
  // The camera fits the bounding sphere (radius sqrt 3) into 1/1.08 of the 30 degree view angle:
  // the unit sphere's silhouette then spans an independently known share of the view height.
  // A view narrower than it is tall fits the horizontal angle instead (viz fitCamera).
  const double narrow = std::min(1.0, static_cast<double>(w) / h);
  const double halfAngle = std::atan(std::tan(15.0 * M_PI / 180.0) * narrow);
  const double distance = 1.08 * std::sqrt(3.0) / std::sin(halfAngle);
  const double diameter = h * std::tan(std::asin(1.0 / distance)) / std::tan(15.0 * M_PI / 180.0);
  EXPECT_NEAR(warmInMiddleRow, diameter, 0.05 * diameter + 3);
  fs::remove_all(folder);
}

TEST(GuiScreenshot, ColoursBySequentialVertexFieldWithAScalarBar) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratchFolder("field");
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  ms::VertexAttributes attributes;
  ms::ScalarField height{"height", {}};
  for (const ms::Vec3& v : sphere.vertices) height.values.push_back(v.z() + 1.0);  // 0 .. 2: sequential
  attributes.scalars.push_back(height);
  ms::writePly(folder / "field.ply", sphere, attributes);
  const fs::path shot = folder / "window.png";
  const Screenshot screenshot = takeScreenshot("--color-by height", shot, folder / "field.ply");
  ASSERT_TRUE(screenshot.problem.empty()) << screenshot.problem;
  const QImage& image = screenshot.image;
  const int x = screenshot.x, y = screenshot.y, w = screenshot.w, h = screenshot.h;
  // The +z pole faces the camera: the field's maximum, viridis yellow (253,231,37) shaded by light.
  const QColor centre = image.pixelColor(x + w / 2, y + h / 2);
  EXPECT_LT(centre.blue() * 2, centre.red()) << "centre is not viridis yellow";
  EXPECT_LT(centre.blue() * 2, centre.green());
  // The scalar bar on the right of the view runs from purple (minimum) to yellow (maximum).
  bool purple = false;
  bool yellow = false;
  // The bar box is sized from its fonts (viz), so in a narrow view it starts further left.
  for (int column = x + w * 70 / 100; column < x + w * 99 / 100; ++column) {
    for (int row = y + h / 5; row < y + h * 4 / 5; ++row) {
      const QColor c = image.pixelColor(column, row);
      purple = purple || (c.blue() > c.green() + 60 && c.red() > c.green() + 30);
      yellow = yellow || (c.red() > 200 && c.green() > 180 && c.blue() < 90);
    }
  }
  EXPECT_TRUE(purple) << "no purple end of a scalar bar";
  EXPECT_TRUE(yellow) << "no yellow end of a scalar bar";
  fs::remove_all(folder);
}

TEST(GuiScreenshot, OpensAProjectAndShowsTheFirstSpecimensLandmarks) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratchFolder("project");
  // An ellipsoid with distinct axes (x longest, z shortest): its principal axes are its pose.
  ms::TriangleMesh ellipsoid = ms::makeIcosphere(3);
  for (ms::Vec3& v : ellipsoid.vertices) v = v.cwiseProduct(ms::Vec3(2.0, 1.5, 1.0));
  ms::writePly(folder / "ball.ply", ellipsoid);
  ms::writePly(folder / "coarse_ball.ply", ms::makeIcosphere(1));
  {
    std::ofstream landmarks(folder / "ball.csv");
    // "pole" where the first view's centre ray meets the ellipsoid: direction (0.45, 1, 0.55)
    // (left, raised towards superior and anterior), scaled onto x²/4 + y²/2.25 + z² = 1.
    const ms::Vec3 d = ms::Vec3(0.45, 1.0, 0.55).normalized();
    const ms::Vec3 pole = d / std::sqrt(std::pow(d.x() / 2.0, 2) + std::pow(d.y() / 1.5, 2) + std::pow(d.z(), 2));
    landmarks << "name,x,y,z\npole," << pole.x() << "," << pole.y() << "," << pole.z() << "\nequator,2,0,0\n";
    std::ofstream coarseLandmarks(folder / "coarse_ball.csv");
    coarseLandmarks << "name,x,y,z\npole,0,0,1\nequator,,,\n";  // one missing
    std::ofstream project(folder / "study.json");
    project << R"({"format": "morphosphere-project", "version": 1, "landmarks": ["pole", "equator"],
                   "specimens": [{"id": "ball", "mesh": "ball.ply", "group": "A", "landmarks": "ball.csv"},
                                 {"id": "coarse", "mesh": "coarse_ball.ply", "group": "B",
                                  "landmarks": "coarse_ball.csv"}]})";
  }
  const fs::path shot = folder / "window.png";
  const Screenshot screenshot = takeScreenshot("", shot, folder / "study.json");
  ASSERT_TRUE(screenshot.problem.empty()) << screenshot.problem;
  const QImage& image = screenshot.image;
  const int x = screenshot.x, y = screenshot.y, w = screenshot.w, h = screenshot.h;
  // The first specimen in its first view (from +y, the left, raised towards +z and +x of its
  // canonical pose): the landmark on that ray (red) sits at the centre, the surface (bone) beside it.
  const QColor centre = image.pixelColor(x + w / 2, y + h / 2);
  EXPECT_GT(centre.red(), centre.green() + 40) << "no landmark sphere at the view centre";
  EXPECT_GT(centre.red(), centre.blue() + 40);
  const QColor beside = image.pixelColor(x + w / 2 + h / 10, y + h / 2);
  EXPECT_GT(beside.red(), beside.blue() + 12);
  EXPECT_LT(std::abs(beside.red() - beside.green()), 40) << "beside the landmark should be bone, not red";
  fs::remove_all(folder);
}

TEST(GuiScreenshot, AnUnreadableFileIsReportedWithItsNameAndTheExitCode) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratchFolder("missing");
  const fs::path missing = folder / "no_such_mesh.ply";
  const fs::path shot = folder / "window.png";
  const RunResult run = runGui("--screenshot '" + shot.string() + "' '" + missing.string() + "'");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("no_such_mesh.ply"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(shot)) << "the window is still grabbed after the error";
  fs::remove_all(folder);
}

TEST(GuiScreenshot, PrepareIsRefusedForAValidSurface) {
  REQUIRE_DISPLAY();
  const fs::path folder = scratchFolder("prepare_valid");
  const fs::path mesh = folder / "icosphere.ply";
  ms::writePly(mesh, ms::makeIcosphere(3));
  const RunResult run = runGui("--prepare --screenshot '" + (folder / "window.png").string() + "' '" + mesh.string() + "'");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("does not need preparation"), std::string::npos) << run.output;
  fs::remove_all(folder);
}

TEST(GuiScreenshot, PreparesAGenus2SkullAndShowsTheDistanceToTheOriginal) {
  REQUIRE_DISPLAY();
  const fs::path skull = fs::path(MORPHOSPHERE_SOURCE_DIR) / ".." / "shared" / "data" / "finch-skulls" / "C.PallidusB.stl";
  if (!fs::exists(skull)) GTEST_SKIP() << "../shared/data/finch-skulls is absent: no genus-2 skull to prepare.";
  const fs::path folder = scratchFolder("prepare_skull");
  const fs::path shot = folder / "window.png";
  const Screenshot screenshot = takeScreenshot("--prepare", shot, skull);
  ASSERT_TRUE(screenshot.problem.empty()) << screenshot.problem;
  const QImage& image = screenshot.image;
  const int x = screenshot.x, y = screenshot.y, w = screenshot.w, h = screenshot.h;
  // Handle cuts move only a few vertices: the braincase at the view centre is at distance ~0, the low
  // end of viridis (68,1,84), purple, not the bone colour of an unprepared surface.
  const QColor centre = image.pixelColor(x + w / 2, y + h / 2);
  EXPECT_GT(centre.blue(), centre.green() + 20) << "centre is not the low end of viridis";
  EXPECT_GT(centre.red(), centre.green()) << "centre is not the low end of viridis";
  fs::remove_all(folder);
}

// --- Wayland -----------------------------------------------------------------------------------
// A headless Wayland compositor (weston) with XWayland, as on a GNOME Wayland session: the program
// must choose Qt's xcb platform itself (app/gui/results/desktop_platform.h) and render its 3D view.

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path != nullptr ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':'))
    if (!folder.empty() && access((fs::path(folder) / program).c_str(), X_OK) == 0) return true;
  return false;
}

bool listedInPackages(const std::string& package) {
  std::ifstream in(fs::path(MORPHOSPHERE_SOURCE_DIR) / "packaging" / "debian-packages.txt");
  std::string line;
  while (std::getline(in, line))
    if (line == package) return true;
  return false;
}

// weston --backend=headless-backend.so --xwayland in a private runtime folder; stopped on destruction.
class HeadlessWeston {
public:
  explicit HeadlessWeston(const fs::path& runtime) : runtime_(runtime), log_(runtime / "weston.log") {
    fs::create_directories(runtime_);
    fs::permissions(runtime_, fs::perms::owner_all, fs::perm_options::replace);
    socket_ = "ms-test-" + std::to_string(::getpid());
    pid_ = fork();
    if (pid_ == 0) {
      setenv("XDG_RUNTIME_DIR", runtime_.c_str(), 1);
      unsetenv("WAYLAND_DISPLAY");
      const std::string socketArg = "--socket=" + socket_;
      const std::string logArg = "--log=" + log_.string();
      execlp("weston", "weston", "--backend=headless-backend.so", socketArg.c_str(), "--xwayland", "--width=1600",
             "--height=1000", "--idle-time=0", logArg.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~HeadlessWeston() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  // The X display of its XWayland (":N"), once weston has started it; "" after `seconds`.
  std::string waitForXDisplay(double seconds) const {
    for (int i = 0; i < seconds * 20; ++i) {
      std::ifstream in(log_);
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      const auto at = text.find("xserver listening on display ");
      if (at != std::string::npos && fs::exists(runtime_ / socket_)) {
        std::istringstream rest(text.substr(at + 29));
        std::string display;
        rest >> display;
        return display;
      }
      usleep(50000);
    }
    return "";
  }
  std::string socket() const { return socket_; }
  std::string log() const {
    std::ifstream in(log_);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }

private:
  fs::path runtime_, log_;
  std::string socket_;
  pid_t pid_ = -1;
};

TEST(GuiScreenshot, RendersTheSphereOnAHeadlessWaylandDesktopThroughXWayland) {
  std::string missing;
  for (const char* program : {"weston", "Xwayland"})
    if (!onPath(program)) missing += std::string(missing.empty() ? "" : ", ") + program;
  if (!missing.empty()) {
    const char* required = std::getenv("MORPHOSPHERE_REQUIRE_DISPLAY");
    const bool listed = listedInPackages("weston") && listedInPackages("xwayland");
    if (required != nullptr && std::string(required) == "1" && listed)
      FAIL() << missing << " not installed, though packaging/debian-packages.txt lists weston and xwayland";
    GTEST_SKIP() << "no headless Wayland desktop to test on: " << missing << " not installed (apt install weston xwayland)";
  }
  const fs::path folder = scratchFolder("wayland");
  const fs::path mesh = folder / "icosphere.ply";
  ms::writePly(mesh, ms::makeIcosphere(3));
  const HeadlessWeston weston(folder / "runtime");
  const std::string display = weston.waitForXDisplay(15);
  ASSERT_FALSE(display.empty()) << "weston did not start XWayland:\n" << weston.log();

  // What a GNOME Wayland session sets; no QT_QPA_PLATFORM, so the program must choose xcb itself.
  const std::string environment = "-u QT_QPA_PLATFORM XDG_SESSION_TYPE=wayland XDG_RUNTIME_DIR='" +
                                  (folder / "runtime").string() + "' WAYLAND_DISPLAY=" + weston.socket() +
                                  " DISPLAY=" + display;
  const Screenshot screenshot = takeScreenshot("", folder / "window.png", mesh, environment);
  ASSERT_TRUE(screenshot.problem.empty()) << screenshot.problem << "\nweston log:\n" << weston.log();
  const QImage& image = screenshot.image;
  ASSERT_GE(screenshot.w, 320);
  ASSERT_LE(screenshot.x + screenshot.w, image.width());
  ASSERT_LE(screenshot.y + screenshot.h, image.height());
  // The surface (warm bone colour) fills the view centre, the cool background its corner.
  const QColor centre = image.pixelColor(screenshot.x + screenshot.w / 2, screenshot.y + screenshot.h / 2);
  const QColor corner = image.pixelColor(screenshot.x + 3, screenshot.y + 3);
  EXPECT_GT(centre.red(), centre.blue() + 12) << "the 3D view shows no surface under XWayland";
  EXPECT_LT(corner.red(), corner.blue()) << "the 3D view shows no background under XWayland";
  fs::create_directories(fs::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts");
  fs::copy_file(folder / "window.png", fs::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "wayland_window.png",
                fs::copy_options::overwrite_existing);
  fs::remove_all(folder);
}

}  // namespace
