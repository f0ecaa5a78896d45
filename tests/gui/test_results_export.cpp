// The results window's exports driven through its menus' code: Export > Figure… with the PCA
// scatter plot of the components the PCA panel shows, and Export > Morph Animation… under its
// progress dialog (written, cancelled, refused). Needs an X display (xvfb-run).
#include "tests/gui/results_gui_fixture.h"

namespace {

using namespace ms::test::results_gui;

// Export > Figure… > PCA scatter plot: the chart of `render --view pca` for the components the PCA
// panel shows (here PC2 on x, PC1 on y), as PNG (the size asked, the same pixels as viz::renderFigure
// with that spec), SVG (well-formed, the axis titles as text) and PDF.
TEST_F(ResultsGui, ExportsThePcaScatterOfTheShownComponents) {
  const fs::path out = scratch.fresh("pca_figure") / "results";
  ASSERT_FALSE(runToEnd(sampleProject("pca_sample"), out, 3).isEmpty());
  ResultsWindow& results = controller_->results();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&results));
  ASSERT_TRUE(results.hasPca());
  ASSERT_GE(results.model()->folder().pca.componentCount(), 2);
  results.findChild<QComboBox*>(QStringLiteral("pcaX"))->setCurrentIndex(1);
  results.findChild<QComboBox*>(QStringLiteral("pcaY"))->setCurrentIndex(0);
  EXPECT_EQ(results.pcaPanel().components(), std::make_pair(2, 1));

  // The dialog offers the plot (with results that have a PCA) and the format sets the suffix.
  FigureRequest initial;
  initial.path = QString::fromStdString((out.parent_path() / "pca.png").string());
  initial.width = 800;
  initial.height = 600;
  ExportFigureDialog dialog(initial, /*tpsAvailable=*/false, results.hasPca(), &results);
  auto* view = dialog.findChild<QComboBox*>(QStringLiteral("figureView"));
  ASSERT_NE(view, nullptr);
  const int pcaItem = view->findData(static_cast<int>(FigureRequest::View::Pca));
  ASSERT_GE(pcaItem, 0);
  EXPECT_EQ(view->itemText(pcaItem), QStringLiteral("PCA scatter plot"));
  view->setCurrentIndex(pcaItem);
  dialog.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
  dialog.grab().save(QString::fromStdString((artefacts() / "export_figure_dialog_pca.png").string()), "PNG");
  const FigureRequest png = dialog.request();
  EXPECT_EQ(png.view, FigureRequest::View::Pca);
  ExportFigureDialog withoutPca(initial, false, /*pcaAvailable=*/false, &results);
  EXPECT_LT(withoutPca.findChild<QComboBox*>(QStringLiteral("figureView"))->findData(static_cast<int>(FigureRequest::View::Pca)), 0);

  // PNG: the size asked, a chart on it, the pixels of render --view pca --pcs 2,1.
  results.exportFigure(png);
  const QImage image(png.path);
  ASSERT_EQ(image.size(), QSize(800, 600));
  const QRgb corner = image.pixel(0, 0);
  int different = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) different += image.pixel(x, y) != corner ? 1 : 0;
  EXPECT_GT(different, 800 * 600 / 100) << "the PCA figure is almost uniform";
  viz::FigureSpec spec;
  spec.view = viz::ViewKind::Pca;
  spec.principalComponents = {2, 1};
  viz::FigureOutput direct;
  direct.path = out.parent_path() / "pca_direct.png";
  direct.width = 800;
  direct.height = 600;
  viz::renderFigure(results.model()->folder().core, spec, direct);
  const QImage expected(QString::fromStdString(direct.path.string()));
  ASSERT_EQ(expected.size(), image.size());
  int off = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) off += image.pixel(x, y) != expected.pixel(x, y) ? 1 : 0;
  EXPECT_LE(off, 800 * 600 / 1000) << "the window's PCA figure is not render's";
  image.save(QString::fromStdString((artefacts() / "export_pca_pc2_pc1.png").string()), "PNG");

  // SVG: well-formed, the axis titles (PC2 on x, PC1 on y) as text.
  dialog.findChild<QComboBox*>(QStringLiteral("figureFormat"))->setCurrentIndex(1);
  const FigureRequest svg = dialog.request();
  EXPECT_EQ(svg.format, QStringLiteral("svg"));
  EXPECT_TRUE(svg.path.endsWith(QStringLiteral("pca.svg"))) << svg.path.toStdString();
  results.exportFigure(svg);
  QFile file(svg.path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&file);
  QString texts;
  while (!xml.atEnd()) {
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QStringLiteral("text"))
      texts += xml.readElementText(QXmlStreamReader::IncludeChildElements) + QLatin1Char('|');
  }
  EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  EXPECT_TRUE(texts.contains(QStringLiteral("PC2 ("))) << texts.toStdString();
  EXPECT_TRUE(texts.contains(QStringLiteral("PC1 ("))) << texts.toStdString();

  // PDF: a PDF file.
  dialog.findChild<QComboBox*>(QStringLiteral("figureFormat"))->setCurrentIndex(2);
  const FigureRequest pdf = dialog.request();
  results.exportFigure(pdf);
  QFile pdfFile(pdf.path);
  ASSERT_TRUE(pdfFile.open(QIODevice::ReadOnly)) << pdf.path.toStdString();
  EXPECT_TRUE(pdfFile.read(5).startsWith("%PDF-"));
  EXPECT_GT(pdfFile.size(), 1000);
}

// Export > Morph Animation… with its window-modal progress dialog: 4 frames and the video, the
// dialog at 4 of 4 at the end; then Cancel clicked after the first frame stops the export there,
// says so in the status bar and leaves neither the folder nor its staging folder.
TEST_F(ResultsGui, ExportsTheMorphAnimationWithProgressAndCancel) {
  const fs::path out = scratch.fresh("animation_progress") / "results";
  ASSERT_FALSE(runToEnd(sampleProject("animation_sample"), out, 3).isEmpty());
  ResultsWindow& results = controller_->results();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&results));

  // The dialog as the export goes, seen from the event loop it keeps running between frames.
  int lastValue = -1, maximum = -1, polls = 0;
  bool modal = false, grabbed = false, cancelAfterFirst = false, cancelClicked = false;
  QTimer watch;
  watch.setInterval(0);
  QObject::connect(&watch, &QTimer::timeout, [&] {
    auto* dialog = results.findChild<QProgressDialog*>();
    if (dialog == nullptr || !dialog->isVisible()) return;
    ++polls;
    lastValue = std::max(lastValue, dialog->value());
    maximum = dialog->maximum();
    modal = dialog->windowModality() == Qt::WindowModal;
    if (!grabbed && dialog->value() >= 2) {
      dialog->grab().save(QString::fromStdString((artefacts() / "animation_progress.png").string()), "PNG");
      grabbed = true;
    }
    if (cancelAfterFirst && !cancelClicked && dialog->value() >= 1) {
      auto* cancel = dialog->findChild<QPushButton*>();
      ASSERT_NE(cancel, nullptr);
      QTest::mouseClick(cancel, Qt::LeftButton);
      cancelClicked = true;
    }
  });
  watch.start();

  const fs::path animation = out.parent_path() / "animation";
  EXPECT_EQ(controller_->exportMorphAnimation(QString::fromStdString(animation.string()), 4),
            ResultsController::AnimationExport::Written);
  for (int k = 0; k < 4; ++k) {
    const QImage frame(QString::fromStdString((animation / ("frame_000" + std::to_string(k) + ".png")).string()));
    EXPECT_EQ(frame.size(), QSize(1280, 960)) << k;
  }
  EXPECT_FALSE(fs::exists(animation / "frame_0004.png"));
  EXPECT_GT(fs::file_size(animation / "morph.ogv"), 0u);
  EXPECT_GT(polls, 0) << "the event loop did not run during the export";
  EXPECT_TRUE(modal);
  EXPECT_EQ(maximum, 4);
  EXPECT_EQ(lastValue, 4) << "the progress dialog did not reach the end";
  EXPECT_TRUE(results.statusBar()->currentMessage().startsWith(QStringLiteral("Wrote"))) << results.statusBar()->currentMessage().toStdString();

  // Cancel after the first frame.
  lastValue = -1;
  cancelAfterFirst = true;
  const fs::path cancelled = out.parent_path() / "cancelled";
  EXPECT_EQ(controller_->exportMorphAnimation(QString::fromStdString(cancelled.string()), 4),
            ResultsController::AnimationExport::Cancelled);
  watch.stop();
  EXPECT_TRUE(cancelClicked);
  EXPECT_EQ(lastValue, 1) << "the export went on after Cancel";
  EXPECT_EQ(results.statusBar()->currentMessage(), QStringLiteral("Animation export cancelled"));
  EXPECT_FALSE(fs::exists(cancelled));
  EXPECT_FALSE(fs::exists(out.parent_path() / ".cancelled.partial"));
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("cancelled"), std::string::npos) << entry.path();
  EXPECT_EQ(results.findChild<QProgressDialog*>(), nullptr) << "the progress dialog outlived the export";

  // A folder that is not empty: an error (stderr in batch mode, else a message box), nothing written.
  EXPECT_EQ(controller_->exportMorphAnimation(QString::fromStdString(animation.string()), 4),
            ResultsController::AnimationExport::Failed);
  const long expectedFiles = 5 + (fs::exists(animation / "morph.mp4") ? 1 : 0);  // 4 frames, the video(s)
  EXPECT_EQ(std::distance(fs::directory_iterator(animation), fs::directory_iterator()), expectedFiles);
}

}  // namespace
