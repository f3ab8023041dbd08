#pragma once
/// \file WorkbenchFixtures.h
/// What the workbench's tests share: the includes, a folder of their own for project files, the
/// small studies they run, and the shipped PVTOL text. Each view's tests are a file of their own
/// (ProblemViewsTest, StudyJobsTest, ProjectFileTest, ResultsViewsTest, TrajectoriesTest), each an
/// executable that ctest runs beside the others.
// The workbench driven through its real widgets under QT_QPA_PLATFORM=offscreen.
#include "../core/session/SessionFixtures.h"
#include "CandidateModel.h"
#include "CandidateSelection.h"
#include "Charts.h"
#include "CodeEditor.h"
#include "ExclusionsView.h"
#include "ExportDialog.h"
#include "ImportanceView.h"
#include "JobRunner.h"
#include "Language.h"
#include "MainWindow.h"
#include "ParallelCoordinates.h"
#include "ProblemEditor.h"
#include "ResultsPanel.h"
#include "SearchSpacePanel.h"
#include "Shown.h"
#include "StudiesPanel.h"
#include "StudyPanel.h"
#include "TradeOffView.h"
#include "TrajectoriesView.h"
#include "base/Machine.h"
#include "design/Certificate.h"
#include "device/ProfileCache.h"
#include "model/Model.h"
#include "session/Devices.h"
#include "session/Documents.h"
#include "session/StudySession.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"
#include <QSet>
#include <QSortFilterProxyModel>
#include <QThread>
#include <set>

#include <sqlite3.h>

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QBarSet>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QHorizontalBarSeries>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMessageBox>
#include <QMetaMethod>
#include <QPlainTextEdit>
#include <QProcess>
#include <QProcessEnvironment>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStackedBarSeries>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QTextBlock>
#include <QTextCursor>
#include <QTimer>
#include <QValueAxis>
#include <QXYSeries>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace mpct;
using namespace mpct::gui;

// ThreadSanitizer (make tsan) aborts in its own fork handler when a threaded process starts a
// child (clang 14: "CHECK failed: tsan_rtl.cpp:234" in ForkAfter), so the tests that run the command
// line as a child process are left to the other builds.
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define MPCT_UNDER_TSAN 1
#endif
#endif
// AddressSanitizer in a child under Xvfb reports the X libraries' own allocations.
#if defined(__SANITIZE_ADDRESS__)
#define MPCT_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MPCT_UNDER_ASAN 1
#endif
#endif
#ifdef MPCT_UNDER_TSAN
#define SKIP_IF_NO_FORK() QSKIP("starts a child process, which ThreadSanitizer cannot follow here")
#else
#define SKIP_IF_NO_FORK() (void)0
#endif

namespace mpct::gui::test {
/// Every window of these tests but the one that answers dialogs: a modal box would wait forever.
inline const WorkbenchOptions kNoDialogs{false};

inline QString tmpPath(const QString& name)
{
    // MPCT_GUI_TMP: the X11 run beside the offscreen one has a folder of its own.
    const QString dir = QString(MPCT_BINARY_DIR) + "/tests/" + qEnvironmentVariable("MPCT_GUI_TMP", "gui_tmp");
    QDir().mkpath(dir);
    for (const char* ext : {"", "-wal", "-shm"})
        QFile::remove(dir + "/" + name + ext);
    return dir + "/" + name;
}

/// A small PVTOL study run by the command line into project `name` (fast solver, model clock,
/// 2 batches of 3), with `extra` options; the project's path.
inline QString studyByCommandLine(const QString& name, int trials, const QStringList& extra)
{
    const QString path = tmpPath(name);
    QProcess cli;
    cli.start(QString(MPCT_BINARY_DIR) + "/app/mpctuner",
              QStringList{"study", QString(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml", "--trials",
                          QString::number(trials), "--batches", "2", "--batch-size", "3", "--clock", "model",
                          "--solver", "fast", "--project", path} +
                  extra);
    if (!cli.waitForFinished(120000) || cli.exitCode() != 0)
        return QString();
    return path;
}

/// Clicks `button` of the message box that opens next (a window built with its dialogs asks).
inline void answerTheNextQuestion(QMessageBox::StandardButton button)
{
    QTimer::singleShot(100, [button] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box && box->button(button))
            box->button(button)->click();
    });
}

inline QList<QPointF> pointsOf(QChart* c, int series)
{
    auto* s = qobject_cast<QXYSeries*>(c->series().value(series));
    return s ? s->points() : QList<QPointF>{};
}

/// The shipped PVTOL document's text.
inline std::string pvtolText() { return mpct::test::exampleText("pvtol.toml"); }

/// A small study with the deterministic clock; with the fast solver it runs in well under a
/// second, with Ipopt (the default) for a few seconds.
inline void configureSmallStudy(MainWindow& w, SolverKind solver = SolverKind::Ipopt)
{
    auto* solvers = w.studyPanel()->findChild<QComboBox*>("solver");
    solvers->setCurrentIndex(solvers->findData(static_cast<int>(solver)));
    w.studyPanel()->findChild<QSpinBox*>("trials")->setValue(6);
    w.studyPanel()->findChild<QSpinBox*>("batches")->setValue(3);
    w.studyPanel()->findChild<QSpinBox*>("batchSize")->setValue(2);
    w.studyPanel()->findChild<QDoubleSpinBox*>("devAcc")->setValue(
        solver == SolverKind::Fast ? 0.005 : 0.3); // as tight for both
    w.studyPanel()->findChild<QSpinBox*>("seed")->setValue(3);
    w.studyPanel()->findChild<QSpinBox*>("jobs")->setValue(1);
    auto* device = w.studyPanel()->findChild<QComboBox*>("device");
    device->setCurrentIndex(1); // this machine, timed by the clock (not its profile: no calibration)
    auto* clock = w.studyPanel()->findChild<QComboBox*>("clock");
    clock->setCurrentIndex(clock->findData(static_cast<int>(ClockKind::Model)));
    // The paper's one window: these tests are about the workbench, and Ipopt's long runs are slow
    // (theLongRunIsShownWhole runs one).
    auto* horizon = w.studyPanel()->findChild<QComboBox*>("horizon");
    horizon->setCurrentIndex(horizon->findData(static_cast<int>(Horizon::Window)));
    // One setting per sigma, so that the tests know the table's rows.
    auto* search = w.studyPanel()->findChild<QComboBox*>("alphaSearch");
    search->setCurrentIndex(search->findData(static_cast<int>(AlphaSearch::Admissible)));
}
} // namespace mpct::gui::test

using namespace mpct::gui::test;
using mpct::test::smallStudy;
