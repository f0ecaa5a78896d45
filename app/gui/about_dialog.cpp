#include "app/gui/about_dialog.h"

#include <QMessageBox>

#include "core/common/version.h"

namespace ms::gui {

QString aboutMorphoSphereHtml() {
  return QStringLiteral(
             "<h3>MorphoSphere %1</h3>"
             "<p>Geometric morphometrics of closed genus-0 surfaces such as brain endocasts, by "
             "landmark-calibrated spherical conformal parameterization.</p>"
             "<p><b>How to cite.</b> The method: Specht M., Lebrun R., Zollikofer C. P. E. (2007), "
             "Visualizing shape transformation between chimpanzee and human braincases, <i>The Visual "
             "Computer</i> 23:743&ndash;751. Please also cite the algorithms it uses: Choi, Lam &amp; Lui (2015) "
             "for the spherical conformal map, Glaun&egrave;s, Vaillant &amp; Miller (2004) for the "
             "landmark-matching diffeomorphisms of the sphere, Gu &amp; Yau (2004) for genus-0 conformal "
             "parameterization. CITATION.cff in the source has the full references.</p>"
             "<p><b>Licence.</b> GNU General Public License, version 3 or later (GPL-3.0-or-later). "
             "Third-party licences: /usr/share/doc/morphosphere/third-party-licenses.md.</p>"
             "<p>3D view: left drag rotates, middle or shift-drag pans, right drag or wheel zooms.</p>")
      .arg(QString::fromLatin1(kVersion));
}

void showAboutDialog(QWidget* parent) {
  QMessageBox::about(parent, QObject::tr("About MorphoSphere"), aboutMorphoSphereHtml());
}

}  // namespace ms::gui
