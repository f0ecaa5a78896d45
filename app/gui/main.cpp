// morphosphere: the desktop application. A thin shell over the core and the viz facade.
//   morphosphere [FILE...]                 open a project (.json) and/or add meshes
//   morphosphere --screenshot PATH FILE... open, render, save a grab of the window to PATH, quit
//   morphosphere --screenshot PATH --prepare FILE   the same after Specimen > Prepare… on the file
//   morphosphere [PROJECT.json] --results DIR       also open a results folder of `run`
#include <functional>

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QElapsedTimer>
#include <QWindow>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <cstdio>

#include "app/gui/main_window.h"
#include "app/gui/results/analysis_panel.h"
#include "core/common/version.h"
#include "app/gui/results/desktop_platform.h"
#include "app/gui/results/results_controller.h"
#include "app/gui/results/window_grab.h"

namespace {

// Saves a grab of the window, including the natively rendered 3D view, and quits. Prints the
// 3D view's rectangle inside the image so that tests can look at exactly that region.
void takeScreenshotAndQuit(ms::gui::MainWindow& window, const QString& path) {
  // Under a window manager (e.g. weston's for XWayland) the window is reparented and exposed some
  // time after show(); grabbing before that gives black. Wait for the exposure (at most 10 s).
  QElapsedTimer exposure;
  exposure.start();
  while (window.windowHandle() != nullptr && !window.windowHandle()->isExposed() && exposure.elapsed() < 10000) {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  window.scene().refresh();
  // Let the window manager and layout settle before the final render and grab.
  QTimer::singleShot(250, &window, [&window, path] {
    // Settle pending layout and expose events, then render synchronously right before the grab.
    QApplication::processEvents();
    window.scene().refresh();
    // The window's own pixels (also under XWayland, where a grab of the screen is black), else
    // the screen's grab (platforms other than xcb).
    QImage image = window.windowHandle() != nullptr ? ms::gui::grabNativeWindow(*window.windowHandle()) : QImage();
    QScreen* screen = window.screen();
    const QPixmap pixmap = !image.isNull() ? QPixmap::fromImage(image)
                           : screen != nullptr ? screen->grabWindow(window.winId())
                                               : QPixmap();
    if (pixmap.isNull() || !pixmap.save(path, "PNG")) {
      std::fprintf(stderr, "morphosphere: could not save the screenshot to %s\n", path.toLocal8Bit().constData());
      QApplication::exit(1);
      return;
    }
    const QRect view = window.sceneRectInWindow();
    const qreal ratio = pixmap.devicePixelRatio();
    std::printf("screenshot %s view %d %d %d %d\n", path.toLocal8Bit().constData(), static_cast<int>(view.x() * ratio),
                static_cast<int>(view.y() * ratio), static_cast<int>(view.width() * ratio),
                static_cast<int>(view.height() * ratio));
    std::fflush(stdout);
    QApplication::exit(window.errorCount() > 0 ? 1 : 0);
  });
}

}  // namespace

int main(int argc, char** argv) {
  // Before QApplication: on a Wayland session the whole program runs on XWayland (desktop_platform.h).
  ms::gui::applyPlatformChoice();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("MorphoSphere"));
  QApplication::setApplicationVersion(QString::fromLatin1(ms::kVersion));
  QApplication::setOrganizationName(QStringLiteral("MorphoSphere"));
  // The desktop entry's name, so that the window and the launcher are one application on Wayland.
  QApplication::setDesktopFileName(QStringLiteral("org.morphosphere.MorphoSphere"));
  QIcon icon;
  for (int size : {16, 24, 32, 48, 64, 128, 256}) icon.addFile(QStringLiteral(":/icons/morphosphere-%1.png").arg(size));
  QApplication::setWindowIcon(icon);

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Geometric morphometrics of closed genus-0 surfaces."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Open FILEs, render, save a grab of the window to PATH and quit "
                                                     "(exit code 1 when anything failed)."),
                                      QStringLiteral("PATH"));
  parser.addOption(screenshot);
  const QCommandLineOption colorBy(QStringList{QStringLiteral("color-by"), QStringLiteral("colour-by")},
                                   QStringLiteral("Colour surfaces by the vertex field NAME (a PLY vertex property) "
                                                  "where they have it."),
                                   QStringLiteral("NAME"));
  parser.addOption(colorBy);
  const QCommandLineOption prepare(QStringLiteral("prepare"),
                                   QStringLiteral("With --screenshot: run Specimen > Prepare… on the current specimen "
                                                  "once the files are open, and grab the window when it is done."));
  parser.addOption(prepare);
  const QCommandLineOption results(QStringLiteral("results"),
                                   QStringLiteral("Open the results folder DIR of a finished run (morphosphere-cli run "
                                                  "--out DIR, or Analysis > Run)."),
                                   QStringLiteral("DIR"));
  parser.addOption(results);
  parser.addPositionalArgument(QStringLiteral("files"), QStringLiteral("Meshes and projects (.json) to open."),
                               QStringLiteral("[FILE...]"));
  parser.process(app);

  const bool batch = parser.isSet(screenshot);
  ms::gui::MainWindow window(batch);
  if (batch) {
    window.resize(1400, 860);  // screenshots: the same size whatever was remembered
    window.autosave().setEnabled(false);  // a scripted run leaves nothing to recover
  }
  else window.restoreWindowGeometry();
  if (parser.isSet(colorBy)) window.setColorBy(parser.value(colorBy).toStdString());
  ms::gui::ResultsController resultsUi(window);
  resultsUi.setBatch(batch);
  QObject::connect(&window, &ms::gui::MainWindow::projectOpened, &resultsUi, &ms::gui::ResultsController::setProjectFile);
  resultsUi.analysis().setDocument(&window.document());  // runs analyse the window's current state
  window.show();
  if (!batch) window.offerRecovery();
  window.openFiles(parser.positionalArguments());
  if (parser.isSet(results) && !resultsUi.openResults(parser.value(results)) && batch) return 1;

  // Runs `then` once the background tasks are done. A task can queue the next one through the
  // event loop (the topology check starts once the read surfaces are added), so idle is confirmed
  // one event-loop turn later. Declared here: the queued calls use it until exec() returns.
  std::function<void(std::function<void()>)> afterTasks;
  if (batch) {
    const QString path = parser.value(screenshot);
    afterTasks = [&window, &afterTasks](std::function<void()> then) {
      if (window.tasks().busy()) {
        QObject::connect(&window.tasks(), &ms::gui::TaskRunner::idle, &window,
                         [&afterTasks, then] { afterTasks(then); }, Qt::SingleShotConnection);
        return;
      }
      QTimer::singleShot(0, &window, [&window, &afterTasks, then] {
        if (window.tasks().busy()) afterTasks(then);
        else then();
      });
    };
    auto grab = [&window, path] { QTimer::singleShot(300, &window, [&window, path] { takeScreenshotAndQuit(window, path); }); };
    if (parser.isSet(prepare)) {
      afterTasks([&window, &afterTasks, grab] {
        QAction* action = window.findChild<QAction*>(QStringLiteral("actionPrepare"));
        if (action == nullptr || !action->isEnabled()) {
          std::fprintf(stderr, "morphosphere: --prepare: the current specimen does not need preparation.\n");
          QApplication::exit(1);
          return;
        }
        action->trigger();
        afterTasks(grab);
      });
    } else {
      afterTasks(grab);
    }
  }
  return QApplication::exec();
}
