#pragma once
/// \file Shown.h
/// Text from a document, a project or a device profile as a label, a table or a message box of the
/// workbench shows it: through printable() (core/base/Escape.h), so that control characters and
/// bidirectional controls are seen as escapes, never acted on or reordered. And core's phrases
/// (core/base/Phrase.h) in the workbench's language, their numbers in the locale's format.

#include "base/Escape.h"
#include "base/Phrase.h"
#include "ocp/DesignVector.h"

#include <QString>

#include <string>

namespace mpct::gui {

inline QString shown(const std::string& text) { return QString::fromStdString(printable(text)); }

/// `phrase` translated (context "Phrase"), its names shown(), its numbers as QLocale() writes them.
QString shown(const Phrase& phrase);

/// A setting as a person reads it: "kappa 2, mu_d 0.55, N_pred 19, n_ctr 17, rho_f 3.53,
/// rho_cstr 9.05e+06, max_iter 17", each real with 3 significant digits in the locale's format
/// (the full precision is in the exports).
QString settingText(const DesignVector& pi);

} // namespace mpct::gui
