#pragma once
// Help > About MorphoSphere: name, version (CMake's project(VERSION)), purpose, how to cite, licence.
#include <QString>

class QWidget;

namespace ms::gui {

// The About box's text (rich text), kept apart from the dialog so that a test can read it.
QString aboutMorphoSphereHtml();

void showAboutDialog(QWidget* parent);

}  // namespace ms::gui
