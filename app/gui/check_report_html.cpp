#include "app/gui/check_report_html.h"

#include <QLocale>
#include <QStringList>

namespace ms::gui {
namespace {

QString row(const QString& name, const QString& value) {
  return QStringLiteral("<tr><td style='padding-right:12px;color:#555'>%1</td><td>%2</td></tr>")
      .arg(name.toHtmlEscaped(), value.toHtmlEscaped());
}

QString yesNo(bool value) { return value ? QObject::tr("yes") : QObject::tr("no"); }

}  // namespace

QString checkReportHtml(const Specimen& s) {
  const QLocale locale;
  QString html = QStringLiteral("<h3 style='margin-bottom:4px'>%1</h3>").arg(QString::fromStdString(s.id).toHtmlEscaped());
  html += QStringLiteral("<p style='color:#555;margin-top:0'>%1</p>")
              .arg(QString::fromStdString(s.meshPath.string()).toHtmlEscaped());
  if (!s.loadError.empty()) {
    html += QStringLiteral("<p style='color:#b0221c'>%1</p>").arg(QString::fromStdString(s.loadError).toHtmlEscaped());
  }
  if (!s.report) return html;
  const TopologyReport& r = *s.report;
  const bool good = r.validGenus0;
  html += QStringLiteral("<p style='font-weight:bold;color:%1'>%2</p>")
              .arg(good ? QStringLiteral("#1b7a3a") : QStringLiteral("#b0221c"),
                   good ? QObject::tr("Closed genus-0 surface: ready for spherical parameterization.")
                        : QObject::tr("Not a closed genus-0 surface."));
  html += QStringLiteral("<table cellspacing='0' cellpadding='1'>");
  html += row(QObject::tr("Vertices"), locale.toString(r.vertices));
  html += row(QObject::tr("Triangles"), locale.toString(r.faces));
  html += row(QObject::tr("Edges"), locale.toString(r.edges));
  html += row(QObject::tr("Components"), locale.toString(r.components));
  html += row(QObject::tr("Euler characteristic"), locale.toString(r.eulerCharacteristic));
  html += row(QObject::tr("Genus"), r.genus ? locale.toString(*r.genus) : QObject::tr("undefined"));
  html += row(QObject::tr("Boundary edges / loops"),
              QStringLiteral("%1 / %2").arg(locale.toString(r.boundaryEdges), locale.toString(r.boundaryLoops)));
  html += row(QObject::tr("Non-manifold edges / vertices"),
              QStringLiteral("%1 / %2").arg(locale.toString(r.nonManifoldEdges), locale.toString(r.nonManifoldVertices)));
  html += row(QObject::tr("Degenerate / duplicate faces"),
              QStringLiteral("%1 / %2").arg(locale.toString(r.degenerateFaces), locale.toString(r.duplicateFaces)));
  html += row(QObject::tr("Unreferenced vertices"), locale.toString(r.unreferencedVertices));
  html += row(QObject::tr("Consistently oriented"), yesNo(r.consistentlyOriented));
  html += row(QObject::tr("Outward oriented"), yesNo(r.outwardOriented));
  html += row(QObject::tr("Area"), locale.toString(r.area, 'g', 6));
  html += row(QObject::tr("Enclosed volume"), locale.toString(r.signedVolume, 'g', 6));
  html += row(QObject::tr("Bounding-box diagonal"), locale.toString(r.bounds.diagonal(), 'g', 6));
  html += row(QObject::tr("Landmarks placed"), QString::fromStdString(landmarkCountText(s.landmarks)));
  if (!s.scalars.empty()) {
    QStringList names;
    for (const ScalarField& field : s.scalars) names << QString::fromStdString(field.name);
    html += row(QObject::tr("Vertex fields (View ▸ Colour By)"), names.join(QStringLiteral(", ")));
  }
  html += QStringLiteral("</table>");
  if (!r.problems.empty()) {
    html += QStringLiteral("<p style='margin-bottom:2px'><b>%1</b></p><ul style='margin-top:0'>").arg(QObject::tr("Problems"));
    for (const std::string& p : r.problems) html += QStringLiteral("<li>%1</li>").arg(QString::fromStdString(p).toHtmlEscaped());
    html += QStringLiteral("</ul>");
  }
  QStringList notes;  // what the reader changed (welding, triangulation), as its own sentences
  for (const std::string& n : s.readInfo.notes) notes << QString::fromStdString(n).toHtmlEscaped();
  for (const std::string& n : s.landmarkNotes) notes << QString::fromStdString(n).toHtmlEscaped();
  if (!notes.isEmpty()) {
    html += QStringLiteral("<p style='color:#555'>%1</p>").arg(notes.join(QStringLiteral("<br>")));
  }
  return html;
}

}  // namespace ms::gui
