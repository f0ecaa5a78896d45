#pragma once
// The check report of one specimen as a small HTML table for the report dock.
#include <QString>

#include "app/gui/specimen.h"

namespace ms::gui {

QString checkReportHtml(const Specimen& specimen);

}  // namespace ms::gui
