#pragma once
/// \file Shown.h
/// Text from a document, a project or a device profile as a label, a table or a message box of the
/// workbench shows it: through printable() (core/base/Escape.h), so that control characters and
/// bidirectional controls are seen as escapes, never acted on or reordered. And core's phrases
/// (core/base/Phrase.h) in the workbench's language, their numbers in the locale's format.

#include "base/Escape.h"
#include "base/Phrase.h"

#include <QString>

#include <string>

namespace mpct::gui {

inline QString shown(const std::string& text) { return QString::fromStdString(printable(text)); }

/// `phrase` translated (context "Phrase"), its names shown(), its numbers as QLocale() writes them.
QString shown(const Phrase& phrase);

} // namespace mpct::gui
