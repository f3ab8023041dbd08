#pragma once
/// \file ExportDialog.h
/// Export of the chosen setting (JSON, C header, the certified controller as C code) or of the
/// results (CSV), through the same exportToPath the command line uses.

#include "session/Exports.h"

#include <QDialog>

class QComboBox;
class QLineEdit;
class QSpinBox;

namespace mpct::gui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `dialogs` false: no message box of its own (WorkbenchOptions::dialogs); a refused export
    /// is then only not written, and an Ipopt setting asked for as code is not re-certified.
    ExportDialog(const ProjectStore& store, long studyId, int candidate, bool dialogs = true,
                 QWidget* parent = nullptr);

    /// Writes the export to `path` (a directory for the controller); false with `error` set on
    /// failure.
    static bool exportTo(const ProjectStore& store, long studyId, ExportFormat format, int candidate,
                         const QString& path, QString* error);

    /// The candidate the user asked to re-certify with the fast solver (an Ipopt setting asked for
    /// as code), or -1.
    int recertifyRequested() const { return m_recertify; }
    /// Where the export was written (absolute), empty until it was.
    const QString& writtenTo() const { return m_written; }
    /// What the window's status bar says of it.
    QString writtenMessage() const;

    void accept() override;

private:
    int m_recertify = -1;
    const ProjectStore& m_store;
    long m_study;
    QComboBox* m_format;
    QSpinBox* m_candidate;
    QLineEdit* m_path;
    QString m_written;
    ExportFormat m_writtenFormat = ExportFormat::SettingJson;
    const bool m_dialogs;
};

} // namespace mpct::gui
