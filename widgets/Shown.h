#pragma once
/// \file Shown.h
/// Text from a document, a project or a device profile as a label, a table or a message box of the
/// workbench shows it: through printable() (core/base/Escape.h), so that control characters and
/// bidirectional controls are seen as escapes, never acted on or reordered.

#include "base/Escape.h"

#include <QString>

#include <string>

namespace mpct::gui {

inline QString shown(const std::string& text) { return QString::fromStdString(printable(text)); }

} // namespace mpct::gui
