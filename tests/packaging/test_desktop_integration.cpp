// What the desktop sees: the MIME type of project files (by name and by content, read by Qt from
// the shipped shared-mime-info XML, as the desktop reads it), the About box's facts and the GUI's
// --version.
#include <gtest/gtest.h>

#include <QMimeDatabase>
#include <QString>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/gui/about_dialog.h"
#include "core/sample/sample_project.h"
#include "tests/cli_check/cli_runner.h"
#include "tests/common/process_scratch.h"

namespace {

namespace fs = std::filesystem;

const ms::test::ProcessScratch scratch("morphosphere_desktop_test_");
const QString kProjectType = QStringLiteral("application/x-morphosphere-project");

// An XDG data folder holding only our MIME package, ahead of the system's folders. Qt reads
// mime/packages/*.xml of each XDG data folder that has no compiled mime.cache.
class ProjectMimeType : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    const fs::path data = scratch.fresh("xdg");
    fs::create_directories(data / "mime" / "packages");
    fs::copy_file(fs::path(MORPHOSPHERE_SOURCE_DIR) / "resources" / "desktop" / "morphosphere.xml",
                  data / "mime" / "packages" / "morphosphere.xml");
    const char* system = std::getenv("XDG_DATA_DIRS");
    const std::string dirs = data.string() + ":" + (system != nullptr && *system != '\0' ? system : "/usr/local/share:/usr/share");
    setenv("XDG_DATA_DIRS", dirs.c_str(), 1);
  }
};

TEST_F(ProjectMimeType, TheBundledSampleProjectIsRecognizedByItsContent) {
  // project.json: the glob says only JSON, the "format" key decides.
  ms::SampleOptions options;
  options.specimensPerGroup = 1;
  options.meshLevel = 1;
  const ms::SampleResult sample = ms::writeSampleProject(scratch.fresh("sample") / "s", options);
  const QMimeDatabase db;
  EXPECT_EQ(db.mimeTypeForFile(QString::fromStdString(sample.projectFile.string()), QMimeDatabase::MatchContent).name(),
            kProjectType);
}

TEST_F(ProjectMimeType, AnMsphJsonNameIsAProjectAndOtherJsonIsNot) {
  const fs::path dir = scratch.fresh("names");
  std::ofstream(dir / "study.msph.json") << "{}\n";
  std::ofstream(dir / "other.json") << "{\n  \"format\": \"morphosphere-run-report\"\n}\n";
  const QMimeDatabase db;
  EXPECT_EQ(db.mimeTypeForFile(QString::fromStdString((dir / "study.msph.json").string()), QMimeDatabase::MatchExtension).name(),
            kProjectType);
  const QMimeType other = db.mimeTypeForFile(QString::fromStdString((dir / "other.json").string()));
  EXPECT_NE(other.name(), kProjectType);
  EXPECT_TRUE(db.mimeTypeForName(kProjectType).inherits(QStringLiteral("application/json")));
}

TEST(Version, TheGuiPrintsTheProjectVersion) {
  // --version is answered before any window exists, so the offscreen platform needs no display.
  const auto r =
      ms::testing::runShell("QT_QPA_PLATFORM=offscreen " + ms::testing::quoted(MORPHOSPHERE_GUI_EXECUTABLE) + " --version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output, "MorphoSphere " MORPHOSPHERE_PROJECT_VERSION "\n");
}

TEST(AboutBox, NamesVersionPurposeCitationAndLicence) {
  const QString text = ms::gui::aboutMorphoSphereHtml();
  EXPECT_TRUE(text.contains(QStringLiteral("MorphoSphere " MORPHOSPHERE_PROJECT_VERSION))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("genus-0")));
  for (const char* cited : {"Specht", "Choi, Lam", "Vaillant", "Gu &amp; Yau", "GPL-3.0-or-later"})
    EXPECT_TRUE(text.contains(QString::fromUtf8(cited))) << cited;
}

}  // namespace
