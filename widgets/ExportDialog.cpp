#include "ExportDialog.h"
#include "ConditionStyle.h"
#include "Shown.h"
#include "solver/SolverRegistry.h"

#include <QFileInfo>

#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>

namespace mpct::gui {

namespace {
/// What the path is called when the user has not named it: per format, in the last folder.
QString defaultName(int format)
{
    switch (static_cast<ExportFormat>(format)) {
    case ExportFormat::SettingJson: return QStringLiteral("setting.json");
    case ExportFormat::SettingHeader: return QStringLiteral("setting.h");
    case ExportFormat::AdmissibleCsv: return QStringLiteral("admissible.csv");
    case ExportFormat::IndicatorsCsv: return QStringLiteral("indicators.csv");
    case ExportFormat::Controller: return QStringLiteral("controller");
    }
    return {};
}
} // namespace

ExportDialog::ExportDialog(const ProjectStore& store, long studyId, int candidate, bool dialogs, QWidget* parent)
    : QDialog(parent), m_store(store), m_study(studyId), m_dialogs(dialogs)
{
    setWindowTitle(tr("Export"));
    m_format = new QComboBox(this);
    m_format->setObjectName("exportFormat");
    m_format->addItem(tr("Chosen setting as JSON"), static_cast<int>(ExportFormat::SettingJson));
    m_format->addItem(tr("Chosen setting as a C header"), static_cast<int>(ExportFormat::SettingHeader));
    m_format->addItem(tr("Admissible settings as CSV"), static_cast<int>(ExportFormat::AdmissibleCsv));
    m_format->addItem(tr("Per-scenario indicators as CSV"), static_cast<int>(ExportFormat::IndicatorsCsv));
    m_format->addItem(tr("Certified controller as C code (a directory)"), static_cast<int>(ExportFormat::Controller));
    m_candidate = new QSpinBox(this);
    m_candidate->setRange(-1, 1000000);
    m_candidate->setSpecialValueText(tr("best admissible"));
    m_candidate->setValue(candidate);
    m_path = new QLineEdit(this);
    m_path->setObjectName("exportPath");
    auto* browse = new QPushButton(tr("Browse..."), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const int f = m_format->currentData().toInt();
        if (f == static_cast<int>(ExportFormat::Controller)) {
            const QString d = QFileDialog::getExistingDirectory(this, tr("Export the controller into"), m_path->text());
            if (!d.isEmpty())
                m_path->setText(d);
            return;
        }
        const QString filter = f == static_cast<int>(ExportFormat::SettingJson)     ? tr("JSON (*.json)")
                               : f == static_cast<int>(ExportFormat::SettingHeader) ? tr("C header (*.h)")
                                                                                    : tr("CSV (*.csv)");
        const QString p = QFileDialog::getSaveFileName(this, tr("Export to"), m_path->text(), filter);
        if (!p.isEmpty())
            m_path->setText(p);
    });
    auto* pathRow = new QHBoxLayout();
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Format"), m_format);
    form->addRow(tr("Candidate"), m_candidate);
    form->addRow(tr("File or directory"), pathRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    form->addRow(buttons);
    // The format and the folder of the last export are offered again (QSettings, as the window's
    // geometry); a default name follows the format until the user types one.
    const QSettings settings;
    if (const int i = m_format->findData(settings.value("export/format", -1).toInt()); i >= 0)
        m_format->setCurrentIndex(i);
    if (const QString folder = settings.value("export/folder").toString(); !folder.isEmpty())
        m_path->setText(QDir(folder).filePath(defaultName(m_format->currentData().toInt())));
    connect(m_format, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        const QFileInfo now(m_path->text());
        for (int i = 0; i < m_format->count(); ++i)
            if (!m_path->text().isEmpty() && now.fileName() == defaultName(m_format->itemData(i).toInt())) {
                m_path->setText(now.dir().filePath(defaultName(m_format->currentData().toInt())));
                return;
            }
    });
}

bool ExportDialog::exportTo(const ProjectStore& store, long studyId, ExportFormat format, int candidate,
                            const QString& path, QString* error)
{
    try {
        exportStudy(store, studyId, format, candidate, path.toStdString());
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = shown(e.what());
        return false;
    }
}

void ExportDialog::accept()
{
    if (m_path->text().isEmpty()) {
        if (m_dialogs)
            QMessageBox::warning(this, tr("Export"),
                                 tr("Choose a file (a directory for the controller) to export to."));
        return;
    }
    const auto format = static_cast<ExportFormat>(m_format->currentData().toInt());
    if (format == ExportFormat::Controller) {
        // An Ipopt setting has no dependency-free code: offered instead, as a job, is phase 2 of
        // it again with the fast solver.
        try {
            const StudyRecord record = loadStudy(m_store, m_study);
            const Candidate& c = chooseCandidate(record, m_study, m_candidate->value());
            if (!solverInfo(c.solver).exportable) {
                if (m_dialogs &&
                    QMessageBox::question(this, tr("Export"),
                                          tr("Candidate %1 was certified with %2, which cannot be exported as "
                                             "dependency-free code. Certify it again with the fast solver (a new "
                                             "study of this project, on the same scenarios), then export that?")
                                              .arg(c.index)
                                              .arg(solverName(c.solver))) == QMessageBox::Yes) {
                    m_recertify = c.index;
                    QDialog::accept();
                }
                return;
            }
        } catch (const std::exception&) {
            // said by the export below, as for any format
        }
    }
    QString err;
    if (!exportTo(m_store, m_study, format, m_candidate->value(), m_path->text(), &err)) {
        if (m_dialogs)
            QMessageBox::critical(this, tr("Export failed"), err);
        return;
    }
    m_written = QFileInfo(m_path->text()).absoluteFilePath();
    m_writtenFormat = format;
    QSettings settings;
    settings.setValue("export/format", static_cast<int>(format));
    settings.setValue("export/folder", QFileInfo(m_written).absolutePath());
    QDialog::accept();
}

QString ExportDialog::writtenMessage() const
{
    if (m_written.isEmpty())
        return {};
    return m_writtenFormat == ExportFormat::Controller
               ? tr("The certified controller is in %1 (make there builds it and its replay; see its README.md)")
                     .arg(m_written)
               : tr("Exported to %1").arg(m_written);
}

} // namespace mpct::gui
