// The workbench driven through its real widgets under QT_QPA_PLATFORM=offscreen.
#include "CandidateModel.h"
#include "CandidateSelection.h"
#include "Charts.h"
#include "CodeEditor.h"
#include "ExclusionsView.h"
#include "ExportDialog.h"
#include "ImportanceView.h"
#include "JobRunner.h"
#include "MainWindow.h"
#include "ParallelCoordinates.h"
#include "ProblemEditor.h"
#include "ResultsPanel.h"
#include "SearchSpacePanel.h"
#include "StudiesPanel.h"
#include "StudyPanel.h"
#include "TradeOffView.h"
#include "TrajectoriesView.h"
#include "design/Certificate.h"
#include "device/ProfileCache.h"
#include "model/Model.h"
#include "session/Documents.h"
#include "session/StudySession.h"
#include "store/ProjectStore.h"
#include "store/StudyRecord.h"
#include <QSortFilterProxyModel>
#include <set>

#include <sqlite3.h>

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QBarSet>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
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

namespace {
/// Every window of these tests but the one that answers dialogs: a modal box would wait forever.
const WorkbenchOptions kNoDialogs{false};

QString tmpPath(const QString& name)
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
QString studyByCommandLine(const QString& name, int trials, const QStringList& extra)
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

QList<QPointF> pointsOf(QChart* c, int series)
{
    auto* s = qobject_cast<QXYSeries*>(c->series().value(series));
    return s ? s->points() : QList<QPointF>{};
}

/// The shipped PVTOL document's text.
std::string pvtolText()
{
    QFile f(QString(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml");
    return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string();
}

/// The defaults at a size the tests run in a blink: the model clock and the paper's window.
StudyOptions smallDefaults(int trials, int batches, int batchSize, std::uint64_t seed)
{
    StudyOptions o = recommendedStudyOptions();
    o.nTrials = trials;
    o.nBatches = batches;
    o.batchSize = batchSize;
    o.seed = seed;
    o.eval.clock = ClockKind::Model;
    o.eval.sim.horizon = Horizon::Window;
    return o;
}

/// A small study with the deterministic clock; with the fast solver it runs in well under a
/// second, with Ipopt (the default) for a few seconds.
void configureSmallStudy(MainWindow& w, SolverKind solver = SolverKind::Ipopt)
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
} // namespace

class WorkbenchTest : public QObject {
    Q_OBJECT
private slots:
    // Every chart keeps a valid range: Qt says "invalid range for value axis: [nan - nan]" otherwise.
    void init() { QTest::failOnWarning(QRegularExpression("invalid range for value axis")); }

    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // The errors cite lines: the editor numbers them, its gutter as wide as the largest number.
    void theEditorNumbersItsLines()
    {
        MainWindow w(kNoDialogs);
        w.resize(1000, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* editor = qobject_cast<CodeEditor*>(w.editor()->textEdit());
        QVERIFY(editor);
        QVERIFY(editor->gutter()->isVisible());
        QCOMPARE(editor->gutter()->objectName(), QString("lineNumbers"));
        const int small = editor->gutterWidth();
        QVERIFY(editor->viewport()->x() >= small); // the text starts right of the gutter
        QString many;
        for (int i = 0; i < 1200; ++i)
            many += "# a line\n";
        editor->setPlainText(many);
        QVERIFY(editor->gutterWidth() > small); // four digits instead of two or three
        QVERIFY(editor->viewport()->x() >= editor->gutterWidth());
        // Painted: the gutter is not the background alone.
        const QImage gutter = editor->gutter()->grab().toImage();
        const QRgb background = gutter.pixel(1, 1);
        bool ink = false;
        for (int y = 0; y < gutter.height() && !ink; ++y)
            for (int x = 0; x < gutter.width() && !ink; ++x)
                ink = gutter.pixel(x, y) != background;
        QVERIFY2(ink, "no line number painted");
    }

    void badExpressionIsMarkedWhereItIs()
    {
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        ProblemEditor* ed = w.editor();
        QVERIFY(ed->problem().has_value());
        // Type a typo into the ODE of thetadot: "gain*u2" -> "gain*u3".
        QPlainTextEdit* text = ed->textEdit();
        const QTextBlock block = text->document()->findBlockByNumber(27); // line 28
        QCOMPARE(block.text(), QString("thetadot = \"gain*u2\""));
        QTextCursor c(block);
        c.setPosition(block.position() + 18); // the "2" of u2
        c.setPosition(block.position() + 19, QTextCursor::KeepAnchor);
        text->setFocus();
        text->setTextCursor(c);
        QTest::keyClicks(text, "3");
        QCOMPARE(text->document()->findBlockByNumber(27).text(), QString("thetadot = \"gain*u3\""));
        QTRY_VERIFY_WITH_TIMEOUT(!ed->problem().has_value(), 3000); // validation is debounced
        QCOMPARE(ed->errorList()->count(), 1);
        QVERIFY2(ed->errorList()->item(0)->text().contains("line 28, column 18"),
                 qPrintable(ed->errorList()->item(0)->text()));
        QVERIFY(ed->errorList()->item(0)->text().contains("unknown name 'u3'"));
        const auto marks = text->extraSelections();
        QCOMPARE(marks.size(), 1);
        QCOMPARE(marks[0].cursor.selectionStart(), block.position() + 17);
        QVERIFY(!w.runAction()->isEnabled());
        // Clicking the error moves the cursor there.
        text->moveCursor(QTextCursor::Start);
        QTest::mouseClick(ed->errorList()->viewport(), Qt::LeftButton, {},
                          ed->errorList()->visualItemRect(ed->errorList()->item(0)).center());
        QCOMPARE(text->textCursor().blockNumber(), 27);
        QCOMPARE(text->textCursor().positionInBlock(), 17);
    }

    void changingABoundUpdatesTheChart()
    {
        MainWindow w(kNoDialogs);
        SearchSpacePanel* s = w.searchSpace();
        // Normalised N_pred curve (series 2) at alpha = 0.5 with sigma = 1: (trunc(5 + 10) - 5) / 20 = 0.5
        QCOMPARE(pointsOf(s->chart(), kNPred).value(25).y(), 0.5);
        auto* nmax = qobject_cast<QSpinBox*>(s->maxControl(kNPred));
        nmax->setValue(15); // N_pred(0.5) = trunc(5 + 5) = 10 -> (10 - 5) / 10 = 0.5 again; use alpha = 0.3
        QCOMPARE(pointsOf(s->chart(), kNPred).value(15).y(), (8 - 5) / 10.0); // trunc(5 + 0.3*10) = 8
        nmax->setValue(25);
        QCOMPARE(pointsOf(s->chart(), kNPred).value(15).y(), (11 - 5) / 20.0); // trunc(5 + 0.3*20) = 11
        s->shapeControl(kNPred)->setValue(2); // alpha^2 at 0.3 = 0.09 -> trunc(5 + 1.8) = 6
        QCOMPARE(pointsOf(s->chart(), kNPred).value(15).y(), (6 - 5) / 20.0);
        QCOMPARE(s->bounds().nPredMax, 25);
        s->sampleCandidates();
        QCOMPARE(s->chart()->series().size(), 20); // the family of sampled curves
    }

    void boundAndShapeSlidersMoveTheBoxesAndTheChart()
    {
        MainWindow w(kNoDialogs);
        w.show();
        w.flow()->setCurrentWidget(w.searchSpace());
        SearchSpacePanel* s = w.searchSpace();
        auto* nmax = qobject_cast<QSpinBox*>(s->maxControl(kNPred));
        auto* slider = s->findChild<QSlider*>("N_pred_max_slider");
        QVERIFY(slider);
        QCOMPARE(slider->value(), 25); // follows its box
        // Dragging by the keyboard: one step right, as a user's arrow key.
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(nmax->value(), 26);
        QCOMPARE(pointsOf(s->chart(), kNPred).value(15).y(), (11 - 5) / 21.0); // trunc(5 + 0.3*21) = 11
        // A mouse drag of the handle to the left end: the box follows, then the chart.
        QStyleOptionSlider opt;
        opt.initFrom(slider);
        opt.orientation = Qt::Horizontal;
        opt.minimum = slider->minimum();
        opt.maximum = slider->maximum();
        opt.sliderPosition = opt.sliderValue = slider->value();
        const QRect handle = slider->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider);
        QTest::mousePress(slider, Qt::LeftButton, {}, handle.center());
        QTest::mouseMove(slider, QPoint(0, handle.center().y()));
        QTest::mouseRelease(slider, Qt::LeftButton, {}, QPoint(0, handle.center().y()));
        QVERIFY2(nmax->value() < 10, qPrintable(QString::number(nmax->value())));
        QCOMPARE(slider->value(), nmax->value());
        // Typed into the box, the handle follows; a penalty's slider is logarithmic.
        nmax->setValue(40);
        QCOMPARE(slider->value(), 40);
        auto* rho = s->findChild<QSlider*>("rho_cstr_max_slider");
        rho->setValue(rho->maximum() / 2); // half way between 1e-3 and 1e12 on a log scale
        QCOMPARE(s->bounds().rhoCstrMax, 3.16e4);
        // The shape slider skips sigma = 0, as its box does.
        auto* shape = s->findChild<QSlider*>("N_pred_sigma_slider");
        QVERIFY(shape);
        shape->setValue(0);
        QCOMPARE(s->shapeControl(kNPred)->value(), -1);
        QCOMPARE(shape->value(), -1);
    }

    // Bounds that cross are flagged on the field at once and keep Run disabled with the reason;
    // a preset, an example or "Reset bounds" start from the defaults again.
    void invertedBoundsDisableRunWithTheReason()
    {
        MainWindow w(kNoDialogs);
        QVERIFY(w.runAction()->isEnabled());
        auto* lo = qobject_cast<QSpinBox*>(w.searchSpace()->minControl(kNPred));
        auto* hi = qobject_cast<QSpinBox*>(w.searchSpace()->maxControl(kNPred));
        QVERIFY(lo && hi);
        QCOMPARE(hi->value(), 25);
        lo->setValue(26);
        const QString why = w.searchSpace()->invalidReason();
        QCOMPARE(why, QString("N_pred: the lower bound 26 is above the upper bound 25"));
        QVERIFY(!w.runAction()->isEnabled());
        QVERIFY2(w.runAction()->toolTip().contains(why), qPrintable(w.runAction()->toolTip()));
        QVERIFY2(w.statusBar()->currentMessage().contains("Run is disabled: " + why),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(!lo->styleSheet().isEmpty() && !hi->styleSheet().isEmpty());
        QCOMPARE(lo->toolTip(), why);
        lo->setValue(20);
        QVERIFY(w.searchSpace()->invalidReason().isEmpty());
        QVERIFY(w.runAction()->isEnabled());
        QVERIFY(lo->styleSheet().isEmpty());
        QVERIFY(w.statusBar()->currentMessage().isEmpty());
        const int defaultMin = DesignBounds{}.nPredMin;
        QTest::mouseClick(w.studyPanel()->findChild<QPushButton*>("presetPaper"), Qt::LeftButton);
        QCOMPARE(lo->value(), defaultMin);
        lo->setValue(12);
        QVERIFY(w.loadExample("cstr"));
        QCOMPARE(lo->value(), defaultMin);
        lo->setValue(12);
        hi->setValue(30);
        w.searchSpace()->shapeControl(kNPred)->setValue(4);
        QTest::mouseClick(w.searchSpace()->findChild<QPushButton*>("resetBounds"), Qt::LeftButton);
        QCOMPARE(lo->value(), defaultMin);
        QCOMPARE(hi->value(), DesignBounds{}.nPredMax);
        QCOMPARE(w.searchSpace()->shapeControl(kNPred)->value(), 1);
    }

    void theNCtrLowerBoundAndTheCertificationBoundAreKept()
    {
        MainWindow w(kNoDialogs);
        auto* nCtrMin = w.searchSpace()->findChild<QSpinBox*>("n_ctr_min");
        QVERIFY(nCtrMin);
        QCOMPARE(w.searchSpace()->findChildren<QSpinBox*>("n_ctr_min").size(), 1); // one box, the one read
        nCtrMin->setValue(7);
        QCOMPARE(w.searchSpace()->bounds().nCtrMin, 7);
        StudyOptions o = w.studyPanel()->options();
        o.certification = CertificationBound::Exact;
        w.studyPanel()->setOptions(o); // as a reopened study does
        QVERIFY(w.studyPanel()->options().certification == CertificationBound::Exact);
    }

    void alphaSearchIsAStudyOption()
    {
        MainWindow w(kNoDialogs);
        auto* search = w.studyPanel()->findChild<QComboBox*>("alphaSearch");
        QVERIFY(search);
        // The defaults are the command line's (the front, the fast solver); the paper's
        // configuration is one click away, and the target device stays as chosen.
        QVERIFY(w.studyPanel()->options().alphaSearch == AlphaSearch::Front);
        QVERIFY(w.studyPanel()->options().eval.solverKind == SolverKind::Fast);
        auto* device = w.studyPanel()->findChild<QComboBox*>("device");
        device->setCurrentIndex(1);
        QTest::mouseClick(w.studyPanel()->findChild<QPushButton*>("presetPaper"), Qt::LeftButton);
        QVERIFY(w.studyPanel()->options().alphaSearch == AlphaSearch::RealTime);
        QVERIFY(w.studyPanel()->options().eval.solverKind == SolverKind::Ipopt);
        QCOMPARE(device->currentIndex(), 1);
        QTest::mouseClick(w.studyPanel()->findChild<QPushButton*>("presetRecommended"), Qt::LeftButton);
        QVERIFY(w.studyPanel()->options().alphaSearch == AlphaSearch::Front);
        search->setCurrentIndex(search->findData(static_cast<int>(AlphaSearch::RealTime)));
        QVERIFY(w.studyPanel()->options().alphaSearch == AlphaSearch::RealTime);
        w.studyPanel()->setOptions(recommendedStudyOptions());
        QCOMPARE(search->currentData().toInt(), static_cast<int>(AlphaSearch::Front));
        // The phase-2 order: the paper's by default, the learned one chosen and reopened.
        auto* order = w.studyPanel()->findChild<QComboBox*>("workOrder");
        QVERIFY(order);
        QVERIFY(w.studyPanel()->options().workOrder == WorkOrder::Batches);
        order->setCurrentIndex(order->findData(static_cast<int>(WorkOrder::Learned)));
        QVERIFY(w.studyPanel()->options().workOrder == WorkOrder::Learned);
        w.studyPanel()->setOptions(recommendedStudyOptions());
        QVERIFY(w.studyPanel()->options().workOrder == WorkOrder::Batches);
        StudyOptions learned = recommendedStudyOptions();
        learned.workOrder = WorkOrder::Learned;
        w.studyPanel()->setOptions(learned); // as a reopened study does
        QCOMPARE(order->currentData().toInt(), static_cast<int>(WorkOrder::Learned));
        // A study whose candidates all failed at alpha = 1 says what to try.
        std::vector<Candidate> frozen(4);
        for (int i = 0; i < 4; ++i) {
            frozen[static_cast<size_t>(i)].index = i;
            frozen[static_cast<size_t>(i)].status = Candidate::Status::Excluded;
            frozen[static_cast<size_t>(i)].exclusion.alpha = 1.0;
            frozen[static_cast<size_t>(i)].exclusion.condition = Condition::Constraints;
        }
        auto* status = w.results()->findChild<QLabel*>("studyStatus");
        QVERIFY(status);
        StudyRecord record;
        record.problem = *w.editor()->problem();
        record.study.id = 1;
        record.study.status = StudyStatus::Finished;
        record.candidates = frozen;
        record.excludedAfterBatch = {4};
        w.results()->showStudy(record, nullptr);
        QVERIFY2(status->text().contains("largest admissible alpha"), qPrintable(status->text()));
        // Candidates that reached one setting are counted as one.
        StudyRecord same = record;
        for (auto& c : same.candidates) {
            c.status = Candidate::Status::Admissible;
            c.pi = DesignVector::parse("kappa=3,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10");
        }
        w.results()->showStudy(same, nullptr);
        QVERIFY2(status->text().contains("4 admissible of 4 candidates, 1 distinct setting"),
                 qPrintable(status->text()));
        QVERIFY2(status->text().contains("the cost / load front (Study tab, alpha search) also tries"),
                 qPrintable(status->text()));
        same.study.options.alphaSearch = AlphaSearch::Front; // the front found no other: nothing to suggest
        w.results()->showStudy(same, nullptr);
        QVERIFY(!status->text().contains("also tries"));
        StudyOptions admissible;
        admissible.alphaSearch = AlphaSearch::Admissible;
        record.study.options = admissible;
        w.results()->showStudy(record, nullptr);
        QVERIFY(!status->text().contains("largest admissible alpha"));
    }

    void aDeviceProfileIsChosenStoredAndShownAgain()
    {
        const QString proj = tmpPath("gui_device.mpcproj");
        const QString profile = QString(MPCT_SOURCE_DIR) + "/resources/devices/pvtol.fast.device.toml";
        const QString bad = tmpPath("bad.device.toml");
        {
            QFile f(profile), out(bad);
            QVERIFY(f.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            out.write(f.readAll().replace("margin = ", "margin = -"));
        }
        long id = 0;
        {
            MainWindow w(kNoDialogs);
            w.show();
            QVERIFY(w.saveProjectAs(proj));
            configureSmallStudy(w, SolverKind::Ipopt);
            StudyPanel* panel = w.studyPanel();
            // A budget the profiled device meets, and the search that keeps settings admissible.
            panel->findChild<QDoubleSpinBox*>("devAcc")->setValue(1.0);
            panel->findChild<QSpinBox*>("batches")->setValue(2);
            panel->findChild<QSpinBox*>("batchSize")->setValue(1);
            auto* search = panel->findChild<QComboBox*>("alphaSearch");
            search->setCurrentIndex(search->findData(static_cast<int>(AlphaSearch::Admissible)));
            auto* device = panel->findChild<QComboBox*>("device");
            auto* clock = panel->findChild<QComboBox*>("clock");
            QCOMPARE(device->count(), 2); // this machine's profile, this machine by the clock
            const QString error = panel->loadDeviceProfile(bad);
            QVERIFY2(error.contains("bad.device.toml:") && error.contains(": margin: must be in [1, 1000]"),
                     qPrintable(error));
            QCOMPARE(device->count(), 2);
            QCOMPARE(panel->loadDeviceProfile(profile), QString());
            QCOMPARE(device->count(), 3);
            QCOMPARE(device->currentIndex(), 2);
            QVERIFY(!clock->isEnabled());
            // The profile is the fast solver's: the solver follows, and the study's options carry it.
            const StudyOptions o = panel->options();
            QVERIFY(o.eval.solverKind == SolverKind::Fast);
            QVERIFY(o.eval.clock == ClockKind::Model);
            QCOMPARE(o.eval.devices.size(), size_t{1});
            QCOMPARE(QString::fromStdString(o.eval.devices[0].name), QString("design machine (2 vCPU EPYC)"));
            QSignalSpy done(&w, &MainWindow::studyFinished);
            w.runAction()->trigger();
            QVERIFY(done.wait(180000));
            id = w.studyId();
            QVERIFY(w.store()->study(id).options.eval.devices == o.eval.devices);
            // The solver-time chart of a stored closed loop: the modelled time, this machine's
            // measured one, and the budget.
            int best = -1;
            for (const auto& c : w.results()->model()->candidates())
                if (c.status == Candidate::Status::Admissible)
                    best = c.index;
            QString statuses;
            for (const auto& c : w.results()->model()->candidates())
                statuses +=
                    QString::fromStdString(std::string(toString(c.status)) + " " + c.exclusion.describe() + "; ");
            QVERIFY2(best >= 0, qPrintable(statuses));
            {
                w.results()->selectCandidate(best);
                QStringList names;
                for (auto* series : w.results()->trajectoryCharts()[3]->series())
                    names << series->name();
                QVERIFY2(names.filter("modelled").size() >= 1, qPrintable(names.join(", ")));
                QVERIFY2(names.filter("measured").size() >= 1, qPrintable(names.join(", ")));
                QVERIFY2(names.filter("budget").size() == 1, qPrintable(names.join(", ")));
            }
            // Back to this machine by its clock: no profile, the clock is the user's again.
            device->setCurrentIndex(1);
            QVERIFY(clock->isEnabled());
            QVERIFY(panel->options().eval.devices.empty());
        }
        MainWindow again(kNoDialogs);
        QVERIFY(again.openProject(proj));
        auto* device = again.studyPanel()->findChild<QComboBox*>("device");
        QCOMPARE(device->currentIndex(), 2); // the reopened study shows its profile
        QCOMPARE(again.studyPanel()->options().eval.devices.size(), size_t{1});
    }

    void smallStudyFillsTheViewsWhileTheWindowStaysResponsive()
    {
        const QString proj = tmpPath("gui_study.mpcproj");
        int studyId = 0;
        {
            MainWindow w(kNoDialogs);
            w.show();
            QVERIFY(w.saveProjectAs(proj));
            configureSmallStudy(w, SolverKind::Fast);
            int ticks = 0;
            QTimer beat;
            connect(&beat, &QTimer::timeout, [&] { ++ticks; });
            beat.start(20);
            QElapsedTimer running;
            running.start();
            QSignalSpy done(&w, &MainWindow::studyFinished);
            QSignalSpy batches(w.runner(), &JobRunner::batchFinished);
            w.runAction()->trigger();
            QVERIFY(w.runner()->isRunning());
            QVERIFY(done.wait(180000));
            beat.stop();
            // The event loop kept turning during the run: at least one tick per 100 ms of it.
            const qint64 ms = running.elapsed();
            QVERIFY2(ticks >= ms / 100, qPrintable(QString("%1 ticks in %2 ms").arg(ticks).arg(ms)));
            QCOMPARE(batches.count(), 3);
            studyId = static_cast<int>(w.studyId());
            CandidateModel* m = w.results()->model();
            QCOMPARE(m->rowCount(), 6);
            int admissible = 0;
            for (const auto& c : m->candidates())
                admissible += c.status == Candidate::Status::Admissible;
            QVERIFY(admissible > 0);
            QCOMPARE(pointsOf(w.results()->exclusionChart(), 0).size(), 3); // one point per batch
            // ... and why, per batch: the stacked counts add up to the excluded candidates.
            auto* reasons = qobject_cast<QStackedBarSeries*>(w.results()->reasonsChart()->series().value(0));
            QVERIFY(reasons);
            QCOMPARE(reasons->barSets().size(), static_cast<qsizetype>(std::size(kFailedConditions)));
            double stacked = 0;
            for (QBarSet* set : reasons->barSets())
                for (int b = 0; b < set->count(); ++b)
                    stacked += set->at(b);
            int excludedNow = 0;
            for (const auto& c : m->candidates())
                excludedNow += c.status == Candidate::Status::Excluded;
            QCOMPARE(static_cast<int>(stacked), excludedNow);
            QCOMPARE(reasons->barSets().front()->count(), 3); // one bar per batch
            // Selecting an admissible candidate draws its trajectories.
            int best = -1;
            for (const auto& c : m->candidates())
                if (c.status == Candidate::Status::Admissible)
                    best = c.index;
            w.results()->selectCandidate(best);
            QCOMPARE(w.results()->selectedCandidate(), best);
            QChart* states = w.results()->trajectoryCharts()[0];
            QVERIFY(states->series().size() >= 6); // nx states (+ set-points)
            QVERIFY(pointsOf(states, 0).size() > 10);
            QVERIFY(pointsOf(w.results()->trajectoryCharts()[3], 0).size() > 0); // solver times
            // Export through the dialog's code path writes JSON that parses.
            const QString out = tmpPath("setting.json");
            QString err;
            QVERIFY2(ExportDialog::exportTo(*w.store(), w.studyId(), ExportFormat::SettingJson, best, out, &err),
                     qPrintable(err));
            QFile f(out);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QJsonObject j = QJsonDocument::fromJson(f.readAll()).object();
            QCOMPARE(j["candidate"].toInt(), best);
            QCOMPARE(j["problem"].toString(), QString("PVTOL"));
            QVERIFY(j["setting"].toObject().contains("kappa"));
            // The certified controller, as C code, through the same dialog code.
            const QString dir = tmpPath("controller");
            QVERIFY2(ExportDialog::exportTo(*w.store(), w.studyId(), ExportFormat::Controller, best, dir, &err),
                     qPrintable(err));
            QFile readme(dir + "/README.md");
            QVERIFY(readme.open(QIODevice::ReadOnly));
            QVERIFY(QString::fromUtf8(readme.readAll()).contains(QString("candidate %1 ").arg(best)));
            QVERIFY(QFile::exists(dir + "/mpct_controller.c"));
        }
        // Reopening shows the study exactly as it was.
        MainWindow again(kNoDialogs);
        QVERIFY(again.openProject(proj));
        QCOMPARE(again.studyId(), studyId);
        QCOMPARE(again.results()->model()->rowCount(), 6);
        QCOMPARE(pointsOf(again.results()->exclusionChart(), 0).size(), 3);
        QVERIFY(again.results()->selectedCandidate() >= 0); // the best one, preselected
        // An excluded candidate has no stored closed loops: the button simulates them.
        int excluded = -1;
        for (const auto& c : again.results()->model()->candidates())
            if (c.status == Candidate::Status::Excluded)
                excluded = c.index;
        QVERIFY(excluded >= 0);
        again.results()->selectCandidate(excluded);
        QVERIFY(again.results()->simulateButton()->isEnabled());
        QVERIFY(again.results()->trajectoryCharts()[0]->series().isEmpty());
        QSignalSpy simulated(&again, &MainWindow::candidateSimulated);
        QTest::mouseClick(again.results()->simulateButton(), Qt::LeftButton);
        QVERIFY(simulated.wait(120000));
        QVERIFY(pointsOf(again.results()->trajectoryCharts()[0], 0).size() > 1);
        QVERIFY(!again.results()->simulateButton()->isEnabled()); // now stored
        QCOMPARE(static_cast<int>(again.store()->trajectories(again.studyId(), excluded).size()),
                 2); // A0 has 2 scenarios
    }

    void cancelAndResumeFromTheGui()
    {
        const QString proj = tmpPath("gui_resume.mpcproj");
        MainWindow w(kNoDialogs);
        QVERIFY(w.saveProjectAs(proj));
        configureSmallStudy(w);
        // In the learned phase-2 order, which a resume must keep.
        auto* order = w.studyPanel()->findChild<QComboBox*>("workOrder");
        order->setCurrentIndex(order->findData(static_cast<int>(WorkOrder::Learned)));
        QSignalSpy done(&w, &MainWindow::studyFinished);
        QSignalSpy progress(w.runner(), &JobRunner::progress);
        w.runAction()->trigger();
        QVERIFY(progress.wait(60000));
        auto* studyStatus = w.results()->findChild<QLabel*>("studyStatus");
        w.togglePause();
        QVERIFY(w.runner()->isPaused());
        QVERIFY2(studyStatus->text().startsWith("Paused"), qPrintable(studyStatus->text()));
        w.togglePause();
        QVERIFY2(studyStatus->text().startsWith("Running"), qPrintable(studyStatus->text()));
        w.cancelStudy();
        QVERIFY(done.wait(30000));
        QVERIFY(w.results()->findChild<QLabel*>("studyStatus") != nullptr);
        const long id = w.studyId();
        const int storedBefore = w.store()->evaluationCount(id);
        QVERIFY(w.store()->study(id).status == StudyStatus::Interrupted);
        w.resumeStudy();
        QVERIFY(done.wait(180000));
        QVERIFY(w.store()->study(id).status == StudyStatus::Finished);
        QVERIFY(w.store()->evaluationCount(id) >= storedBefore);
        QCOMPARE(w.results()->model()->rowCount(), 6);
        QVERIFY(w.store()->study(id).options.workOrder == WorkOrder::Learned);
    }

    // A study stopped after two batches of phase 2, reopened: the window shows where it stands
    // from the stored evaluations (the candidates are only written at the end), not an empty study.
    void anInterruptedStudyReopensWithWhatIsStored()
    {
        const QString proj = tmpPath("gui_interrupted.mpcproj");
        StudyResult stopped;
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            auto session = StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallDefaults(8, 5, 2, 4));
            struct StopAfterTwo final : StudyObserver {
                bool stop = false;
                void batchFinished(int batch, int) override { stop = stop || batch >= 2; }
                bool cancelRequested() override { return stop; }
            } observer;
            stopped = session->run(SessionOptions{}, &observer);
            QVERIFY(stopped.cancelled);
        }
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(proj));
        QCOMPARE(w.results()->model()->rowCount(), static_cast<int>(stopped.candidates.size()));
        auto* status = w.results()->findChild<QLabel*>("studyStatus");
        QVERIFY2(status->text().contains("interrupted after batch 3 of 5"), qPrintable(status->text()));
        QVERIFY2(status->text().contains("Resume continues"), qPrintable(status->text()));
        int excluded = 0, surviving = 0;
        for (const Candidate& c : stopped.candidates) {
            excluded += c.status == Candidate::Status::Excluded;
            surviving += c.status == Candidate::Status::Admissible;
        }
        QVERIFY2(status->text().contains(QString("%1 surviving so far").arg(surviving)), qPrintable(status->text()));
        QVERIFY2(status->text().contains(QString("%1 excluded").arg(excluded)), qPrintable(status->text()));
        // The table holds each candidate's stored state: its partial cost, its exclusion.
        auto* model = w.results()->model();
        for (int r = 0; r < model->rowCount(); ++r) {
            const int index = model->index(r, 0).data().toInt();
            const Candidate& c = stopped.candidates[static_cast<size_t>(index)];
            const QString shown = model->index(r, 1).data().toString();
            QCOMPARE(shown, c.status == Candidate::Status::Excluded ? QString("excluded") : QString("admissible"));
        }
        auto* resume = w.findChild<QAction*>("resumeAction");
        QVERIFY(resume && resume->isEnabled());
        QVERIFY2(w.results()->findChild<QLabel*>("certificate")->isHidden(), "no certificate for an unfinished study");
    }

    // Quitting with edits that are not in the project asks: Cancel keeps the window, Save stores
    // the text, Discard drops it.
    void unsavedEditsAskBeforeQuitting()
    {
        auto answer = [](QMessageBox::StandardButton b) {
            QTimer::singleShot(100, [b] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (box && box->button(b))
                    box->button(b)->click();
            });
        };
        const QString proj = tmpPath("gui_unsaved.mpcproj");
        {
            MainWindow w; // with its dialogs: the questions are the test
            w.show();
            QVERIFY(w.saveProjectAs(proj));
            QVERIFY(!w.editor()->isModified());
            QVERIFY2(w.close(), "nothing edited: no question");
        }
        MainWindow w; // with its dialogs: the questions are the test
        w.show();
        QVERIFY(w.openProject(proj));
        QPlainTextEdit* text = w.editor()->textEdit();
        text->moveCursor(QTextCursor::End);
        text->insertPlainText("\n# an edit\n");
        QVERIFY(w.editor()->isModified());
        answer(QMessageBox::Cancel);
        QVERIFY(!w.close());
        QVERIFY(w.isVisible());
        answer(QMessageBox::Save);
        QVERIFY(w.close());
        QVERIFY(w.store()->problems().back().text.find("# an edit") != std::string::npos);
        w.show();
        text->insertPlainText("# dropped\n");
        const size_t stored = w.store()->problems().size();
        answer(QMessageBox::Discard);
        QVERIFY(w.close());
        QCOMPARE(w.store()->problems().size(), stored);
    }

    // One certificate: the workbench states the conditions the report states, word for word in
    // English (a long run with noise, a disturbance step and a set-point step: every phrase).
    void theCertificateIsTheReportsInEnglish()
    {
        const QString proj = tmpPath("gui_certificate.mpcproj");
        for (const char* ext : {"", "-wal", "-shm"})
            QFile::remove(proj + ext);
        QFile f(QString(MPCT_SOURCE_DIR) + "/resources/examples/pvtol_deployed.toml");
        QVERIFY(f.open(QIODevice::ReadOnly));
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            StudyOptions o = smallDefaults(4, 2, 2, 2);
            o.eval.sim.horizon = Horizon::LongRun;
            o.eval.sim.scenarioSignals = true;
            StudySession::create(store.get(), f.readAll().toStdString(), "pvtol_deployed.toml", o)
                ->run(SessionOptions{}, nullptr);
        }
        const QLocale before;
        QLocale::setDefault(QLocale::c());
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(proj));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        const std::string report = certificateStatement(record.problem, record.study.options, record.candidates);
        QLocale::setDefault(before);
        QVERIFY2(!report.empty(), "the study certified nothing: no sentence to compare");
        QVERIFY(report.find("set-point step") != std::string::npos && report.find("with noise") != std::string::npos);
        auto* certificate = w.results()->findChild<QLabel*>("certificate");
        QVERIFY(certificate);
        QCOMPARE(certificate->text(), "Certificate: " + QString::fromStdString(report));
    }

    // An edit saved on quit is what the project reopens with, and what its next study runs: the
    // editor showed the study's text before, and the saved edit was lost.
    void anEditSavedOnQuitIsWhatReopensAndWhatTheNextStudyRuns()
    {
        const QString proj = tmpPath("gui_saved_on_quit.mpcproj");
        for (const char* ext : {"", "-wal", "-shm"})
            QFile::remove(proj + ext);
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallDefaults(4, 2, 2, 3))
                ->run(SessionOptions{}, nullptr);
        }
        {
            MainWindow w; // with its dialogs: Save is answered on quit
            w.show();
            QVERIFY(w.openProject(proj));
            QPlainTextEdit* text = w.editor()->textEdit();
            text->moveCursor(QTextCursor::End);
            text->insertPlainText("\n# saved on quit\n");
            QTimer::singleShot(100, [] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (box && box->button(QMessageBox::Save))
                    box->button(QMessageBox::Save)->click();
            });
            QVERIFY(w.close());
        }
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(proj));
        QVERIFY2(w.editor()->text().contains("# saved on quit"), "the project reopens with the text saved last");
        QVERIFY(!w.editor()->isModified());
        configureSmallStudy(w, SolverKind::Fast);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        QVERIFY(done.wait(120000));
        const StudyRecord next = loadStudy(*w.store(), w.studyId());
        QCOMPARE(w.studyId(), 2L);
        QVERIFY(next.stored.text.find("# saved on quit") != std::string::npos);
        // Reopened once more, the project still shows that text (the study saved the same one).
        MainWindow again(kNoDialogs);
        QVERIFY(again.openProject(proj));
        QVERIFY(again.editor()->text().contains("# saved on quit"));
    }

    // A project of two studies: both listed with what differs, a click shows one, and the two
    // compared overlay their fronts and exclusion curves and list the options they differ in.
    void theStudyListSwitchesStudiesAndComparesTwo()
    {
        const QString proj = tmpPath("gui_two_studies.mpcproj");
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            const std::string text = pvtolText();
            StudyOptions o = smallDefaults(6, 3, 2, 3);
            StudySession::create(store.get(), text, "pvtol.toml", o)->run(SessionOptions{}, nullptr);
            o.alphaSearch = AlphaSearch::Admissible;
            o.bounds.nPredMax = 15;
            StudySession::create(store.get(), text, "pvtol.toml", o)->run(SessionOptions{}, nullptr);
        }
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(w.openProject(proj));
        QCOMPARE(w.studyId(), 2L); // the latest, shown and selected
        QTableWidget* list = w.studies()->table();
        QCOMPARE(list->rowCount(), 2);
        QCOMPARE(list->selectionModel()->selectedRows().size(), 1);
        QCOMPARE(list->selectionModel()->selectedRows().front().row(), 1);
        for (int r = 0; r < 2; ++r) {
            const StudyRecord record = loadStudy(*w.store(), r + 1);
            const auto admissible = admissibleByCost(record.candidates);
            QCOMPARE(list->item(r, 0)->text(), QString::number(r + 1));
            QCOMPARE(list->item(r, 2)->text(), QString("PVTOL"));
            QCOMPARE(list->item(r, 4)->text(), QString("finished"));
            QCOMPARE(list->item(r, 5)->text(), QString::number(admissible.size()));
            QCOMPARE(list->item(r, 6)->text(), QString::number(distinctSettings(admissible).size()));
        }
        QVERIFY2(list->item(1, 3)->toolTip().contains("alpha_search: front / admissible"),
                 qPrintable(list->item(1, 3)->toolTip()));
        QVERIFY(!list->item(0, 3)->toolTip().contains("alpha_search"));
        // A click shows study 1.
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0, 0)).center());
        QCOMPARE(w.studyId(), 1L);
        QVERIFY(w.results()->findChild<QLabel*>("studyStatus")->text().startsWith("Study 1:"));
        // Both selected: compared.
        auto* compare = w.studies()->findChild<QPushButton*>("compareStudies");
        QVERIFY(!compare->isEnabled());
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::ControlModifier,
                          list->visualItemRect(list->item(1, 0)).center());
        QCOMPARE(list->selectionModel()->selectedRows().size(), 2);
        QCOMPARE(w.studyId(), 1L); // selecting a second study compares, it does not switch
        QVERIFY(compare->isEnabled());
        QTest::mouseClick(compare, Qt::LeftButton);
        QCOMPARE(w.studies()->frontChart()->series().size(), 4);     // a line and its points per study
        QCOMPARE(w.studies()->exclusionChart()->series().size(), 2); // one curve per study
        const QString diff = w.studies()->differences()->text();
        QVERIFY2(diff.contains("Studies 1 / 2 differ in:"), qPrintable(diff));
        QVERIFY2(diff.contains("alpha_search: front / admissible"), qPrintable(diff));
        QVERIFY2(diff.contains("bounds.N_pred: [5,25] / [5,15]"), qPrintable(diff));
        QVERIFY(!diff.contains("seed"));
        const StudyRecord second = loadStudy(*w.store(), 2);
        const auto* curve = qobject_cast<QXYSeries*>(w.studies()->exclusionChart()->series()[1]);
        QCOMPARE(curve->count(), static_cast<int>(second.excludedAfterBatch.size()));
        QCOMPARE(curve->at(2).y(), 100.0 * second.excludedAfterBatch[2] / second.candidates.size());
    }

    // An untitled project that holds a study (the window that made it crashed) is offered again.
    void anUntitledProjectWithAStudyIsOfferedAgain()
    {
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        QDir().mkpath(dir);
        const QString lost = dir + "/untitled-20261219-010203-004.mpcproj";
        const QString empty = dir + "/untitled-20261219-010203-005.mpcproj";
        for (const QString& p : {lost, empty})
            for (const char* ext : {"", "-wal", "-shm"})
                QFile::remove(p + ext);
        {
            auto store = ProjectStore::open(lost.toStdString(), ProjectStore::Mode::Create);
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallDefaults(2, 2, 1, 1))
                ->run(SessionOptions{}, nullptr);
            ProjectStore::open(empty.toStdString(), ProjectStore::Mode::Create);
        }
        QSettings().remove("recentProjects");
        MainWindow w(kNoDialogs);
        const QStringList recent = QSettings().value("recentProjects").toStringList();
        QVERIFY2(recent.contains(lost), qPrintable(recent.join(", ")));
        QVERIFY(!recent.contains(empty));
        QVERIFY2(w.statusBar()->currentMessage().contains("untitled-20261219-010203-004.mpcproj"),
                 qPrintable(w.statusBar()->currentMessage()));
        // Saved under a name, it is that project now: the untitled file is gone, its study kept.
        QVERIFY(w.openProject(lost));
        const QString named = tmpPath("gui_recovered.mpcproj");
        QVERIFY(w.saveProjectAs(named));
        QVERIFY(!QFile::exists(lost));
        QCOMPARE(static_cast<int>(w.store()->studies().size()), 1);
        for (const QString& p : {lost, empty})
            for (const char* ext : {"", "-wal", "-shm"})
                QFile::remove(p + ext);
    }

    void oneJobAtATimeAndClosingCancelsAndJoins()
    {
        const QString proj = tmpPath("gui_jobs.mpcproj");
        long id = 0;
        {
            MainWindow w(kNoDialogs);
            QVERIFY(w.saveProjectAs(proj));
            configureSmallStudy(w, SolverKind::Ipopt);
            w.studyPanel()->findChild<QSpinBox*>("trials")->setValue(12);
            QSignalSpy progress(w.runner(), &JobRunner::progress);
            w.runAction()->trigger();
            QVERIFY(w.runner()->isRunning());
            QVERIFY(w.runner()->kind() == JobKind::Study);
            // While the study runs nothing else long starts: refused, said, never concurrent.
            QVERIFY(!w.simulateCandidate(0));
            QVERIFY(w.statusBar()->currentMessage().contains("wait for the running job"));
            w.calibrateDevice(SolverKind::Fast);
            QVERIFY(w.runner()->kind() == JobKind::Study);
            QVERIFY(!w.recertifyCandidate(0));
            QVERIFY(!w.runAction()->isEnabled());
            QVERIFY(w.runner()->isRunning());
            QVERIFY(progress.wait(60000));
            id = w.studyId();
            // Closing with the job running cancels it and waits for its thread.
            QVERIFY(w.close());
            QVERIFY(!w.runner()->isRunning());
        }
        auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::ReadOnly);
        QVERIFY(store->study(id).status == StudyStatus::Interrupted);
    }

    void theSelectionStaysOnItsCandidateWhileAStudyRuns()
    {
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(w.saveProjectAs(tmpPath("gui_selection.mpcproj")));
        configureSmallStudy(w, SolverKind::Ipopt);
        w.studyPanel()->findChild<QDoubleSpinBox*>("devAcc")->setValue(0.05); // cheap settings: a short study
        QSignalSpy updates(w.runner(), &JobRunner::candidatesUpdated);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        QVERIFY(updates.wait(60000));
        w.results()->selectCandidate(5);
        QCOMPARE(w.results()->selectedCandidate(), 5);
        int checked = 0;
        QElapsedTimer limit;
        limit.start();
        while (w.runner()->isRunning() && limit.elapsed() < 120000)
            if (updates.wait(200) && w.runner()->isRunning()) { // a finished study is shown afresh, best first
                QCOMPARE(w.results()->selectedCandidate(), 5);
                ++checked;
            }
        QVERIFY(checked >= 1);
        QVERIFY(done.count() == 1 || done.wait(60000));
    }

    void theLongRunIsShownWhole()
    {
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(w.saveProjectAs(tmpPath("gui_longrun.mpcproj")));
        configureSmallStudy(w, SolverKind::Fast);
        auto* horizon = w.studyPanel()->findChild<QComboBox*>("horizon");
        horizon->setCurrentIndex(horizon->findData(static_cast<int>(Horizon::LongRun)));
        QVERIFY(w.studyPanel()->options().eval.sim.horizon == Horizon::LongRun);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        QVERIFY(done.wait(180000));
        // What is certified, in the report's words.
        auto* certificate = w.results()->findChild<QLabel*>("certificate");
        QVERIFY(certificate && certificate->isVisible());
        QVERIFY2(certificate->text().contains("each closed loop settled by T_max = 10 s (y, z and theta within"),
                 qPrintable(certificate->text()));
        // The best setting's stored closed loops last until they settled, past the window T, and the
        // states chart marks where.
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        const auto best = admissibleByCost(record.candidates);
        QVERIFY(!best.empty());
        w.results()->selectCandidate(best.front()->index);
        const auto loops = loadTrajectories(*w.store(), record, best.front()->index);
        QVERIFY(!loops.empty());
        for (const StoredTrajectory& t : loops) {
            QVERIFY(t.result.settles);
            QVERIFY(t.result.tSettle > 0.5);
            QCOMPARE(t.result.t.back(), t.result.tSettle);
        }
        w.results()->tabs()->setCurrentIndex(3);
        QChart* states = w.results()->trajectoryCharts()[0];
        bool marked = false;
        for (QAbstractSeries* s : states->series())
            if (s->name().startsWith("settled")) {
                const auto* line = qobject_cast<QLineSeries*>(s);
                QVERIFY(line && line->count() == 2);
                QCOMPARE(line->at(0).x(), loops.front().result.tSettle);
                marked = true;
            }
        QVERIFY(marked);
        double last = 0;
        for (const QPointF& p : pointsOf(states, 0))
            last = std::max(last, p.x());
        QCOMPARE(last, loops.front().result.tSettle);
        // The workbench's own study settings start from the command line's: the long run.
        MainWindow fresh(kNoDialogs);
        QVERIFY(fresh.studyPanel()->options().eval.sim.horizon == Horizon::LongRun);
    }

    // The sequence that aborted the workbench: Run, Follow the run, tab switches while closed loops
    // arrive (a sample kept while the tab was hidden, drawn when it comes back), Cancel, Resume.
    // Every sample drawn must be one the job finished: its controls within their bounds.
    // A loop's updates are drawn every tau_u, which the loop carries: a live long-run loop (no
    // candidate in the table yet) ran 40 updates past its 10-update window, and was drawn 4 times
    // too spread when tau_u was guessed from its duration over its window's m.
    void aLoopsUpdatesAreDrawnEveryTauU()
    {
        const Document doc = readDocument(pvtolText(), "pvtol.toml");
        QVERIFY(doc.problem);
        StudyRecord record;
        record.problem = *doc.problem;
        record.study.options = smallDefaults(4, 2, 2, 3);
        record.batches = {drawScenarios(record.problem, 1, 1)};
        ResultsPanel panel;
        panel.resize(1400, 900);
        panel.show();
        panel.showStudy(record, nullptr);
        panel.tabs()->setCurrentWidget(panel.trajectories());
        TrajectoriesView& view = *panel.trajectories();
        auto sample = std::make_shared<ClosedLoopTap::Sample>();
        ClosedLoopResult& r = sample->result;
        r.tauU = 0.06; // kappa = 3 at tau = 0.02
        r.m = 10;
        const int updates = 50;
        for (int i = 0; i <= updates * 3; ++i) {
            r.t.push_back(i * 0.02);
            r.x.push_back(std::vector<double>(6, 0.0));
            r.u.push_back(std::vector<double>(2, 0.0));
            r.violation.push_back(0.0);
        }
        for (int k = 0; k < updates; ++k) {
            r.tSolver.push_back(1e-4);
            r.Jol.push_back(100.0 / (k + 1));
            r.iterations.push_back(3);
        }
        r.budget = 0.06;
        view.showLive(sample);
        QList<QPointF> jol;
        for (QChart* c : view.charts())
            for (QAbstractSeries* series : c->series())
                if (series->name().startsWith("J_ol"))
                    jol = qobject_cast<QXYSeries*>(series)->points();
        QCOMPARE(jol.size(), updates);
        QVERIFY2(std::abs(jol.back().x() - (updates - 1) * 0.06) < 1e-9, qPrintable(QString::number(jol.back().x())));
    }

    void theLiveViewSurvivesTabSwitchesCancelAndResume()
    {
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(w.saveProjectAs(tmpPath("gui_live_tabs.mpcproj")));
        configureSmallStudy(w, SolverKind::Ipopt);
        // Long enough to run through the switches on a fast machine (about 10 s with Ipopt here;
        // ThreadSanitizer makes Ipopt's callbacks 30 times slower, and 8 batches are a minute).
#ifdef MPCT_UNDER_TSAN
        const int batches = 8;
#else
        const int batches = 30;
#endif
        w.studyPanel()->findChild<QSpinBox*>("batches")->setValue(batches);
        w.studyPanel()->findChild<QSpinBox*>("batchSize")->setValue(3);
        auto* follow = w.results()->findChild<QCheckBox*>("followRun");
        QVERIFY(follow && follow->isChecked());
        const Problem problem = *w.editor()->problem();
        auto controlsWithinBounds = [&] {
            const QChart* controls = w.results()->trajectoryCharts()[1];
            for (QAbstractSeries* series : controls->series()) {
                const auto* line = qobject_cast<QXYSeries*>(series);
                if (!line)
                    continue;
                for (const QPointF& p : line->points()) {
                    if (!std::isfinite(p.y()))
                        return false;
                    for (size_t i = 0; i < problem.uMin.size(); ++i)
                        if (series->name().startsWith(QString::fromStdString(problem.u[i])) &&
                            (p.y() < problem.uMin[i] - 1e-9 || p.y() > problem.uMax[i] + 1e-9))
                            return false;
                }
            }
            return true;
        };
        QSignalSpy live(w.runner(), &JobRunner::liveClosedLoop);
        w.runAction()->trigger();
        w.results()->tabs()->setCurrentIndex(3);
        QVERIFY(live.wait(60000));
        int switches = 0;
        const int shownBefore = w.results()->liveShown();
        for (; switches < 20 && w.runner()->isRunning(); ++switches) {
            w.results()->tabs()->setCurrentIndex(switches % 2 == 0 ? 0 : 3);
            QTest::qWait(60); // about four switches per sample (the tap keeps one per 250 ms)
            QVERIFY(controlsWithinBounds());
        }
        QCOMPARE(switches, 20);
        QVERIFY2(w.results()->liveShown() > shownBefore, "no sample kept while hidden was drawn on return");
        w.cancelStudy();
        QTRY_VERIFY_WITH_TIMEOUT(!w.runner()->isRunning(), 60000);
        w.results()->tabs()->setCurrentIndex(3);
        QVERIFY(controlsWithinBounds());

        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.resumeStudy();
        QVERIFY(w.runner()->isRunning());
        for (int i = 0; i < 6 && w.runner()->isRunning(); ++i) {
            w.results()->tabs()->setCurrentIndex(i % 2 == 0 ? 0 : 3);
            QTest::qWait(60);
        }
        QVERIFY(done.count() == 1 || done.wait(240000));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        QCOMPARE(static_cast<int>(record.excludedAfterBatch.size()), batches);
        w.results()->tabs()->setCurrentIndex(3);
        QVERIFY(controlsWithinBounds());
    }

    void theTrajectoriesFollowTheRunThenTwoCandidatesOverlay()
    {
        MainWindow w(kNoDialogs);
        w.show();
        QVERIFY(w.saveProjectAs(tmpPath("gui_live.mpcproj")));
        configureSmallStudy(w, SolverKind::Ipopt); // jobs 1: the closed loops run in this process
        w.studyPanel()->findChild<QDoubleSpinBox*>("devAcc")->setValue(0.05);
        auto* follow = w.results()->findChild<QCheckBox*>("followRun");
        QVERIFY(follow && follow->isChecked());
        auto* list = w.results()->findChild<QListWidget*>("scenarioList");
        QSignalSpy live(w.runner(), &JobRunner::liveClosedLoop);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        w.results()->tabs()->setCurrentIndex(3); // drawn only where it is seen
        // While it runs: the closed loop just simulated, in the trajectory charts.
        QVERIFY(live.wait(60000));
        QVERIFY(w.runner()->isRunning());
        QVERIFY(w.results()->liveShown() >= 1);
        QCOMPARE(list->count(), 1);
        QVERIFY(list->item(0)->text().startsWith("live: batch "));
        QVERIFY(!w.results()->trajectoryCharts()[0]->series().isEmpty());    // states
        QVERIFY(pointsOf(w.results()->trajectoryCharts()[3], 0).size() > 0); // solver times
        // The job writes through a connection of its own: the window's sees its evaluations
        // arrive while it runs (WAL: readers and the writer do not block each other).
        const size_t seen = w.store()->evaluations(w.studyId()).size();
        QTRY_VERIFY_WITH_TIMEOUT(!w.runner()->isRunning() || w.store()->evaluations(w.studyId()).size() > seen, 30000);
        // Unchecked, the samples that keep coming are not drawn.
        follow->setChecked(false);
        const int shown = w.results()->liveShown();
        if (w.runner()->isRunning())
            live.wait(2000);
        QCOMPARE(w.results()->liveShown(), shown);
        QVERIFY(done.count() == 1 || done.wait(120000));
        QVERIFY(!list->item(0)->text().startsWith("live"));

        // Two candidates with stored closed loops, selected together: overlaid, tagged by candidate.
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        const auto best = admissibleByCost(record.candidates);
        QVERIFY2(best.size() >= 2, "the study has fewer than two admissible settings to compare");
        w.results()->selectCandidate(best[0]->index);
        const int row = w.results()->model()->rowOf(best[1]->index);
        auto* proxy = w.results()->table()->model();
        int proxyRow = -1;
        for (int r = 0; r < proxy->rowCount(); ++r)
            if (proxy->index(r, 0).data().toInt() == best[1]->index)
                proxyRow = r;
        QVERIFY(row >= 0 && proxyRow >= 0);
        w.results()->table()->selectionModel()->select(proxy->index(proxyRow, 0),
                                                       QItemSelectionModel::Select | QItemSelectionModel::Rows);
        QCOMPARE(w.results()->selectedCandidates().size(), 2);
        QCOMPARE(w.results()->selectedCandidate(), best[0]->index); // the current row stays first
        QStringList names;
        for (QAbstractSeries* series : w.results()->trajectoryCharts()[0]->series())
            names << series->name();
        const QString a = QString(" #%1").arg(best[0]->index), b = QString(" #%1").arg(best[1]->index);
        QVERIFY2(std::any_of(names.begin(), names.end(), [&](const QString& n) { return n.endsWith(a); }),
                 qPrintable(names.join(", ")));
        QVERIFY2(std::any_of(names.begin(), names.end(), [&](const QString& n) { return n.endsWith(b); }),
                 qPrintable(names.join(", ")));
        // The two loops differ by their line style; the legend names each state once (the first
        // loop's), so it does not grow with the overlay, and the caption says which style is which.
        QChart* states = w.results()->trajectoryCharts()[0];
        std::set<Qt::PenStyle> styles;
        int shownMarkers = 0;
        for (QAbstractSeries* series : states->series()) {
            auto* line = qobject_cast<QLineSeries*>(series);
            if (line && (line->name().endsWith(a) || line->name().endsWith(b)) && line->name().startsWith("y "))
                styles.insert(line->pen().style());
            for (QLegendMarker* m : states->legend()->markers(series))
                shownMarkers += m->isVisible();
        }
        QCOMPARE(styles.size(), size_t{2});
        QVERIFY2(shownMarkers <= static_cast<int>(record.problem.x.size()) + 1,
                 qPrintable(QString::number(shownMarkers)));
        const QString caption = w.results()->findChild<QLabel*>("trajectoriesCaption")->text();
        QVERIFY2(caption.contains("solid") && caption.contains("dashed"), qPrintable(caption));

        // One budget line per distinct budget (dev_acc tau_u): two updating periods, two red
        // lines at their levels in their loops' styles; one period, one line.
        const double tau = record.problem.tau;
        const bool samePeriod = best[0]->pi.tauU(tau) == best[1]->pi.tauU(tau);
        std::set<double> levels;
        std::set<Qt::PenStyle> budgetStyles;
        int budgetLines = 0;
        for (QAbstractSeries* series : w.results()->trajectoryCharts()[3]->series()) {
            auto* line = qobject_cast<QLineSeries*>(series);
            if (!line || line->name() != "budget")
                continue;
            ++budgetLines;
            levels.insert(line->points().front().y());
            budgetStyles.insert(line->pen().style());
            QCOMPARE(line->pen().color(), QColor(Qt::red));
        }
        QCOMPARE(budgetLines, samePeriod ? 1 : 2);
        QCOMPARE(levels.size(), static_cast<size_t>(budgetLines));
        if (!samePeriod) {
            QCOMPARE(budgetStyles, (std::set<Qt::PenStyle>{Qt::SolidLine, Qt::DashLine}));
            QVERIFY2(caption.contains("each red budget line"), qPrintable(caption));
        }
    }

    void thisMachinesProfileIsCalibratedAsAJobThenTheStudyRuns()
    {
        const QString cache = tmpPath("cache");
        QDir(cache).removeRecursively();
        qputenv("MPCT_CACHE_DIR", cache.toUtf8());
        MainWindow w(kNoDialogs);
        QVERIFY(w.loadExample("cstr"));
        QVERIFY(w.saveProjectAs(tmpPath("gui_machine.mpcproj")));
        configureSmallStudy(w, SolverKind::Fast);
        w.studyPanel()->findChild<QSpinBox*>("trials")->setValue(3);
        w.studyPanel()->findChild<QDoubleSpinBox*>("T")->setValue(1.0); // CSTR's slowest tau_u is 0.5 s
        auto* device = w.studyPanel()->findChild<QComboBox*>("device");
        device->setCurrentIndex(0); // this machine's profile: the default
        QVERIFY(w.studyPanel()->usesThisMachineProfile());
        const std::string hash = modelHash(*w.editor()->problem());

        // Cancelled at once: nothing is cached, nothing runs after it.
        QSignalSpy calibrated(&w, &MainWindow::calibrated);
        w.calibrateDevice(SolverKind::Fast);
        QVERIFY(w.runner()->kind() == JobKind::Calibrate);
        w.cancelStudy();
        QVERIFY(calibrated.wait(120000));
        QCOMPARE(calibrated.last().at(0).toBool(), false);
        QVERIFY(!readCachedProfile(hash, SolverKind::Fast));

        // Run: this machine has no profile yet, so the study's job calibrates it first (the
        // session's device policy, with progress), then runs the study with it.
        QSignalSpy done(&w, &MainWindow::studyFinished);
        QSignalSpy calibrating(w.runner(), &JobRunner::calibrating);
        w.runAction()->trigger();
        QVERIFY(w.runner()->isRunning());
        QVERIFY(w.runner()->kind() == JobKind::Study);
        QVERIFY(!calibrating.isEmpty() || calibrating.wait(60000)); // it may have come already
        QVERIFY(calibrating.first().at(0).value<SolverKind>() == SolverKind::Fast);
        QVERIFY(calibrated.wait(300000));
        QCOMPARE(calibrated.last().at(0).toBool(), true);
        QVERIFY(readCachedProfile(hash, SolverKind::Fast).has_value());
        QVERIFY(done.wait(300000));
        const StudyOptions stored = w.store()->study(w.studyId()).options;
        QCOMPARE(stored.eval.devices.size(), size_t{1});
        QCOMPARE(QString::fromStdString(stored.eval.devices[0].name), QString("this machine"));
        QVERIFY(stored.eval.clock == ClockKind::Model);
        qunsetenv("MPCT_CACHE_DIR");
    }

    void anIpoptSettingIsRecertifiedAsAJobThenExportsAsCode()
    {
        MainWindow w(kNoDialogs);
        QVERIFY(w.saveProjectAs(tmpPath("gui_recertify.mpcproj")));
        configureSmallStudy(w, SolverKind::Ipopt);
        w.studyPanel()->findChild<QDoubleSpinBox*>("devAcc")->setValue(0.05);
        // Seed 1: with seed 3 the best Ipopt setting fails with the fast solver (see
        // ControllerExportTest); here the re-certified setting is to be exported.
        w.studyPanel()->findChild<QSpinBox*>("seed")->setValue(1);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        QVERIFY(done.wait(180000));
        const long first = w.studyId();
        const StudyRecord record = loadStudy(*w.store(), first);
        const auto best = admissibleByCost(record.candidates);
        QVERIFY(!best.empty());
        const int k = best.front()->index;
        QString err;
        QVERIFY(!ExportDialog::exportTo(*w.store(), first, ExportFormat::Controller, k, tmpPath("ipopt-ctrl"), &err));
        QVERIFY2(err.contains("certified with Ipopt"), qPrintable(err));
        QVERIFY(w.recertifyCandidate(k));
        QVERIFY(w.runner()->kind() == JobKind::Recertify);
        QVERIFY(done.wait(180000));
        const long second = w.studyId();
        QVERIFY(second != first);
        const StudyRecord again = loadStudy(*w.store(), second);
        QCOMPARE(again.candidates.size(), size_t{1});
        QVERIFY(again.candidates.front().solver == SolverKind::Fast);
        QVERIFY(again.candidates.front().pi == best.front()->pi);
        QVERIFY(again.candidates.front().status == Candidate::Status::Admissible);
        QVERIFY2(ExportDialog::exportTo(*w.store(), second, ExportFormat::Controller, k, tmpPath("fast-ctrl"), &err),
                 qPrintable(err));
        QVERIFY(QFile::exists(tmpPath("fast-ctrl") + "/mpct_controller.c"));
        QVERIFY(w.results()->model()->rowCount() == 1); // the re-certification's study is shown
    }

    void theTradeOffChartDrawsTheCertifiedFrontAndAClickSelectsItsSetting()
    {
        SKIP_IF_NO_FORK();
        // A front study written by the command line, opened in the workbench.
        const QString path = studyByCommandLine("front.mpcproj", 12, {"--alpha-search", "front"});
        QVERIFY(!path.isEmpty());
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(path));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        const auto front = certifiedFront(record.candidates);
        QVERIFY2(front.size() >= 2, "the study's front has fewer than two settings: nothing to compare");
        QLineSeries* line = nullptr;
        QScatterSeries* all = nullptr;
        for (QAbstractSeries* s : w.results()->tradeOffChart()->series()) {
            if (s->name() == "certified front")
                line = qobject_cast<QLineSeries*>(s);
            if (s->name() == "admissible")
                all = qobject_cast<QScatterSeries*>(s);
        }
        QVERIFY(line && all);
        QCOMPARE(line->count(), static_cast<int>(front.size()));
        QCOMPARE(all->count(), static_cast<int>(admissibleByCost(record.candidates).size()));
        for (int i = 0; i < line->count(); ++i) {
            QCOMPARE(line->at(i).x(), front[static_cast<size_t>(i)]->load());
            QCOMPARE(line->at(i).y(), front[static_cast<size_t>(i)]->meanCost());
        }
        // Hovering a point of the front says which setting it is, with its cost and load.
        auto* tradeOff = w.results()->findChild<TradeOffView*>();
        QVERIFY(tradeOff);
        emit line->hovered(line->at(0), true);
        const QString tip = tradeOff->lastTip();
        QVERIFY2(tip.startsWith(QString("Candidate %1 (").arg(front.front()->index)), qPrintable(tip));
        QVERIFY2(tip.contains(QString::fromStdString(front.front()->pi.str())), qPrintable(tip));
        QVERIFY2(tip.contains("cost ") && tip.contains("load "), qPrintable(tip));
        // A click next to the front's last point selects that setting (the table follows), which
        // Export then writes.
        const QPointF last = line->at(line->count() - 1);
        emit line->clicked(QPointF(last.x() * 1.0001, last.y()));
        QCOMPARE(w.results()->selectedCandidate(), front.back()->index);
        // One selection for every view: the chart rings that point, the table's current row is
        // it, and the Trajectories tab says whose closed loops it draws.
        auto ring = [&w]() -> QScatterSeries* {
            for (QAbstractSeries* s : w.results()->tradeOffChart()->series())
                if (s->name() == "selected")
                    return qobject_cast<QScatterSeries*>(s);
            return nullptr;
        };
        QVERIFY(ring());
        QCOMPARE(ring()->count(), 1);
        QCOMPARE(ring()->at(0), last);
        const QModelIndex row = w.results()->table()->selectionModel()->currentIndex();
        QCOMPARE(w.results()
                     ->model()
                     ->candidates()[static_cast<size_t>(w.results()->selection()->proxy()->mapToSource(row).row())]
                     .index,
                 front.back()->index);
        auto* caption = w.results()->findChild<QLabel*>("trajectoriesCaption");
        QVERIFY(caption);
        QVERIFY2(caption->text().contains(QString("candidate %1 (").arg(front.back()->index)),
                 qPrintable(caption->text()));
        QVERIFY2(caption->text().contains("x0 = ("), qPrintable(caption->text()));
        // Back from the table: another row moves the ring to its point.
        const Candidate* other = front.front();
        w.results()->table()->selectionModel()->setCurrentIndex(
            w.results()->selection()->proxy()->mapFromSource(
                w.results()->model()->index(w.results()->model()->rowOf(other->index), 0)),
            QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        QCOMPARE(ring()->count(), 1);
        QCOMPARE(ring()->at(0), QPointF(other->load(), other->meanCost()));
        // Its closed loops, or why there are none.
        const bool stored = !loadTrajectories(*w.store(), record, other->index).empty();
        QVERIFY2(caption->text().contains(stored
                                              ? QString("candidate %1 (").arg(other->index)
                                              : QString("Candidate %1 has no stored closed loops").arg(other->index)),
                 qPrintable(caption->text()));
        emit line->clicked(QPointF(last.x() * 1.0001, last.y()));
        QString err;
        const QString out = tmpPath("front-point.json");
        QVERIFY2(ExportDialog::exportTo(*w.store(), w.studyId(), ExportFormat::SettingJson,
                                        w.results()->selectedCandidate(), out, &err),
                 qPrintable(err));
        QFile json(out);
        QVERIFY(json.open(QIODevice::ReadOnly));
        QVERIFY(json.readAll().contains(QByteArray("\"max_iter\": ") + QByteArray::number(front.back()->pi.max_iter)));
        // The dialog, driven: it writes the chosen candidate's rows only and says where.
        ExportDialog d(*w.store(), w.studyId(), front.back()->index, false);
        auto* format = d.findChild<QComboBox*>("exportFormat");
        format->setCurrentIndex(format->findData(static_cast<int>(ExportFormat::IndicatorsCsv)));
        const QString csv = tmpPath("front-point.csv");
        d.findChild<QLineEdit*>("exportPath")->setText(csv);
        d.accept();
        QCOMPARE(d.writtenTo(), QFileInfo(csv).absoluteFilePath());
        QVERIFY2(d.writtenMessage().contains(QFileInfo(csv).absoluteFilePath()), qPrintable(d.writtenMessage()));
        QFile rows(csv);
        QVERIFY(rows.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(rows.readAll()).split('\n', Qt::SkipEmptyParts);
        QVERIFY(lines.size() > 1);
        for (int i = 1; i < lines.size(); ++i)
            QCOMPARE(lines[i].section(',', 0, 0).toInt(), front.back()->index);
    }

    // The paper's search on a fast device stops every candidate at alpha = 1, one and the same
    // setting: the table says how many each row stands for, groups them on request, and the
    // status counts the distinct ones.
    void frenchNumbersUseTheDecimalComma()
    {
        SKIP_IF_NO_FORK();
        const QString path = studyByCommandLine("french.mpcproj", 8, {});
        QVERIFY(!path.isEmpty());
        const QLocale before;
        QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
        struct Restore {
            QLocale l;
            ~Restore() { QLocale::setDefault(l); }
        } restore{before};
        MainWindow w(kNoDialogs);
        w.resize(1600, 1000);
        w.show();
        QVERIFY(w.openProject(path));
        const QRegularExpression comma("\\d,\\d");
        // The certificate: "avec une confiance de 0,999" or, untranslated, "with confidence 0,999".
        auto* certificate = w.results()->findChild<QLabel*>("certificate");
        QVERIFY(certificate && certificate->isVisible());
        QVERIFY2(certificate->text().contains("0,999") && !certificate->text().contains("0.999"),
                 qPrintable(certificate->text()));
        // The table: every cost and C_RT of an admissible setting.
        auto* table = w.results()->findChild<QTableView*>("candidateTable");
        QVERIFY(table);
        QAbstractItemModel* m = table->model();
        int costs = 0;
        for (int r = 0; r < m->rowCount(); ++r) {
            const QString cost = m->index(r, CandidateModel::Cost).data().toString();
            if (cost.isEmpty())
                continue;
            ++costs;
            QVERIFY2(!cost.contains('.'), qPrintable(cost));
            const QString crt = m->index(r, CandidateModel::CRT).data().toString();
            QVERIFY2(comma.match(crt).hasMatch(), qPrintable(crt));
        }
        QVERIFY(costs > 0);
        // A chart's axis labels, as drawn: the trade-off chart's tick labels in the scene.
        w.results()->findChild<QTabWidget*>()->setCurrentIndex(2);
        QTest::qWait(200);
        QChart* chart = w.results()->tradeOffChart();
        QVERIFY(chart && chart->scene());
        int withComma = 0, withPoint = 0;
        const QRegularExpression point("\\d\\.\\d");
        for (QGraphicsItem* item : chart->scene()->items()) {
            QString text;
            if (auto* t = dynamic_cast<QGraphicsTextItem*>(item))
                text = t->toPlainText();
            else if (auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(item))
                text = t->text();
            withComma += comma.match(text).hasMatch();
            withPoint += point.match(text).hasMatch();
        }
        QVERIFY2(withComma >= 2, qPrintable(QString("%1 tick labels with a comma").arg(withComma)));
        QCOMPARE(withPoint, 0);

        // The Exclusions tab's whole-number axes are labelled too (Qt 6.4 draws none for "%d" in
        // a chart that localizes its numbers): a count of 0 and at least two more whole numbers
        // (batches, counts) on both charts.
        w.results()->findChild<QTabWidget*>()->setCurrentIndex(0);
        QTest::qWait(200);
        auto* exclusions = w.results()->findChild<ExclusionsView*>();
        QVERIFY(exclusions);
        for (QChart* c : {exclusions->exclusionChart(), exclusions->reasonsChart()}) {
            QVERIFY(c->scene());
            QStringList texts;
            for (QGraphicsItem* item : c->scene()->items())
                if (auto* t = dynamic_cast<QGraphicsTextItem*>(item); t && t->isVisible())
                    texts << t->toPlainText();
            const QRegularExpression whole("^\\d+$");
            QVERIFY2(texts.contains("0") && texts.filter(whole).size() >= 3,
                     qPrintable(c->title() + ": " + texts.join(" | ")));
        }
    }

    void wholeNumberAxesTickOnWholeNumbers()
    {
        // Counts and batches: "%.0f" labels (Qt 6.4 draws none for "%d" in a localized chart), and
        // a short range gets one tick per unit instead of Qt's five (0 to 1 read 0, 0, 1, 1, 1).
        for (const auto& [hi, ticks] : std::vector<std::pair<double, int>>{{1, 2}, {2, 3}, {3, 4}, {4, 5}, {20, 5}}) {
            QValueAxis axis;
            axis.setRange(0, hi);
            integerLabels(&axis);
            QCOMPARE(axis.labelFormat(), QString("%.0f"));
            QCOMPARE(axis.tickCount(), ticks);
            const double step = hi / (axis.tickCount() - 1);
            QCOMPARE(step, std::round(step));
        }
    }

    void identicalSettingsAreGroupedAndCounted()
    {
        SKIP_IF_NO_FORK();
        const QString path = studyByCommandLine("same.mpcproj", 10, {"--alpha-search", "realtime"});
        QVERIFY(!path.isEmpty());
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(path));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        std::vector<const Candidate*> all;
        for (const Candidate& c : record.candidates)
            all.push_back(&c);
        const auto distinct = distinctSettings(all);
        QVERIFY2(distinct.size() < record.candidates.size(), "no two candidates are one setting here");
        CandidateModel* model = w.results()->model();
        QCOMPARE(model->distinctSettings(), static_cast<int>(distinct.size()));
        // The "same" column of a row of the largest group says how many it stands for.
        const auto largest = std::max_element(distinct.begin(), distinct.end(),
                                              [](const auto& a, const auto& b) { return a.second < b.second; });
        const int row = model->rowOf(largest->first->index);
        QCOMPARE(model->data(model->index(row, CandidateModel::Same), Qt::DisplayRole).toString(),
                 QString("x%1").arg(largest->second));
        const QString status = w.results()->findChild<QLabel*>("studyStatus")->text();
        QVERIFY2(status.contains(distinct.size() == 1 ? QString("1 distinct setting in all")
                                                      : QString("%1 distinct settings in all").arg(distinct.size())),
                 qPrintable(status));
        QAbstractItemModel* table = w.results()->table()->model();
        QCOMPARE(table->rowCount(), static_cast<int>(record.candidates.size()));
        auto* group = w.results()->findChild<QCheckBox*>("groupIdentical");
        QVERIFY(group);
        group->setChecked(true);
        QCOMPARE(table->rowCount(), static_cast<int>(distinct.size()));
        group->setChecked(false);
        QCOMPARE(table->rowCount(), static_cast<int>(record.candidates.size()));
    }

    // Is it a good controller? Its closed loop run past what the study stored, as a job, for two
    // candidates at once, drawn over the stored loops.
    void aLongerClosedLoopRunsAsAJobAndIsOverlaid()
    {
        SKIP_IF_NO_FORK();
        const QString path = studyByCommandLine("longer.mpcproj", 8, {});
        QVERIFY(!path.isEmpty());
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(path));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        const auto best = admissibleByCost(record.candidates);
        QVERIFY2(best.size() >= 2, "fewer than two admissible settings to overlay");
        TrajectoriesView* view = w.results()->trajectories();
        w.results()->tabs()->setCurrentWidget(view);
        // The default: twice T_max in the long run.
        QCOMPARE(view->longerHorizon()->value(), 2 * record.problem.settleTMax());
        // Two candidates selected (the table's Ctrl+click), both with stored loops.
        auto* sel = w.results()->selection();
        sel->select(best[0]->index);
        const QModelIndex second =
            sel->proxy()->mapFromSource(w.results()->model()->index(w.results()->model()->rowOf(best[1]->index), 0));
        sel->selectionModel()->select(second, QItemSelectionModel::Select | QItemSelectionModel::Rows);
        QCOMPARE(sel->selected().size(), 2);
        view->longerHorizon()->setValue(12.0);
        QVERIFY(view->longerButton()->isEnabled());
        QSignalSpy done(&w, &MainWindow::longerSimulated);
        view->longerButton()->click();
        QVERIFY(w.runner()->isRunning());
        QVERIFY(w.runner()->kind() == JobKind::SimulateLonger);
        QVERIFY(done.wait(120000));
        QCOMPARE(done.first().at(0).toBool(), true);
        // The states chart: each candidate's longer loop, to 12 s (past T_max), in place of its stored one.
        std::set<QString> longer;
        double end = 0;
        for (QAbstractSeries* a : w.results()->trajectoryCharts()[0]->series())
            if (a->name().contains("(to 12")) {              // round(12 s / tau_u) updates
                longer.insert(a->name().section(' ', 1, 1)); // the candidate tag "#k"
                auto* xy = qobject_cast<QXYSeries*>(a);
                end = std::max(end, xy->at(xy->count() - 1).x());
            }
        QStringList names;
        for (QAbstractSeries* a : w.results()->trajectoryCharts()[0]->series())
            names << a->name();
        QVERIFY2(longer.size() == 2, qPrintable(names.join(", ")));
        QVERIFY(longer.count(QString("#%1").arg(best[0]->index)) && longer.count(QString("#%1").arg(best[1]->index)));
        QVERIFY2(std::fabs(end - 12.0) < 0.2, qPrintable(QString::number(end)));
        // Nothing of it is stored: the project's closed loops are the study's.
        for (const StoredTrajectory& t : loadTrajectories(*w.store(), record, best[0]->index))
            QVERIFY(t.result.t.back() < 11.0);
    }

    void aBrushOnTheParallelCoordinatesFiltersTheCandidateTable()
    {
        SKIP_IF_NO_FORK();
        const QString path = studyByCommandLine("parallel.mpcproj", 16, {});
        QVERIFY(!path.isEmpty());
        MainWindow w(kNoDialogs);
        w.resize(1400, 900);
        w.show();
        QVERIFY(w.openProject(path));
        const StudyRecord record = loadStudy(*w.store(), w.studyId());
        ParallelCoordinates* pc = w.results()->parallelCoordinates();
        w.results()->tabs()->setCurrentWidget(pc);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // One polyline per candidate, plus the axes: the seven components, the cost and the load.
        QCOMPARE(pc->chart()->series().size(), static_cast<int>(record.candidates.size()) + ParallelCoordinates::kAxes);
        int admissible = 0;
        double c0 = INFINITY, c1 = -INFINITY;
        for (const Candidate& c : record.candidates)
            if (c.status == Candidate::Status::Admissible) {
                ++admissible;
                c0 = std::min(c0, c.meanCost());
                c1 = std::max(c1, c.meanCost());
            }
        QVERIFY(admissible > 0 && admissible < static_cast<int>(record.candidates.size()));
        // Each axis is labelled with real values: the bounds at its ends, decades on the penalties',
        // the admissible costs' range on the cost axis; the admissible lines go on to cost and load.
        {
            const DesignBounds& b = record.study.options.bounds;
            const auto iter = pc->tickLabels(kMaxIter);
            QCOMPARE(iter.front().second, QLocale().toString(b.maxIterMin));
            QCOMPARE(iter.back().second, QLocale().toString(b.maxIterMax));
            const auto rho = pc->tickLabels(kRhoCstr);
            QVERIFY(rho.size() >= 3);
            for (size_t i = 1; i + 1 < rho.size(); ++i)
                QVERIFY2(rho[i].second.startsWith("1e"), qPrintable(rho[i].second));
            QCOMPARE(pc->axis(ParallelCoordinates::kCostAxis).lo, c0);
            QCOMPARE(pc->axis(ParallelCoordinates::kCostAxis).hi, c1);
            int longLines = 0;
            for (QAbstractSeries* series : pc->chart()->series())
                if (auto* line = qobject_cast<QLineSeries*>(series);
                    line && line->count() == ParallelCoordinates::kAxes)
                    ++longLines;
            QCOMPARE(longLines, admissible);
        }
        QAbstractItemModel* table = w.results()->table()->model();
        QCOMPARE(table->rowCount(), static_cast<int>(record.candidates.size()));
        // Drag along the max_iter axis over its lower 40 %, with the mouse.
        auto at = [pc](double axis, double y) {
            return pc->mapFromScene(pc->chart()->mapToScene(pc->chart()->mapToPosition(QPointF(axis, y))));
        };
        QWidget* vp = pc->viewport();
        QTest::mousePress(vp, Qt::LeftButton, {}, at(kMaxIter, 0.0));
        QTest::mouseMove(vp, at(kMaxIter, 0.2));
        QTest::mouseRelease(vp, Qt::LeftButton, {}, at(kMaxIter, 0.4));
        QVERIFY(pc->brush(kMaxIter).has_value());
        const auto [lo, hi] = *pc->brush(kMaxIter);
        QVERIFY(lo < 0.02 && std::fabs(hi - 0.4) < 0.02);
        const DesignBounds& b = record.study.options.bounds;
        int inside = 0;
        for (const Candidate& c : record.candidates) {
            const double u = double(c.pi.max_iter - b.maxIterMin) / (b.maxIterMax - b.maxIterMin);
            inside += c.status != Candidate::Status::Pending && u >= lo && u <= hi;
        }
        QVERIFY2(inside > 0 && inside < static_cast<int>(record.candidates.size()), "a brush that keeps all or none");
        QCOMPARE(table->rowCount(), inside);
        for (int r = 0; r < table->rowCount(); ++r) {
            const int idx = table->index(r, CandidateModel::Index).data().toInt();
            const int maxIter = table->index(r, CandidateModel::MaxIter).data().toInt();
            QVERIFY2(double(maxIter - b.maxIterMin) / (b.maxIterMax - b.maxIterMin) <= hi + 1e-12,
                     qPrintable(QString("candidate %1 max_iter %2").arg(idx).arg(maxIter)));
        }
        // The status filter and the brush combine; a click on the axis clears the brush.
        auto* status = w.results()->findChild<QComboBox*>("statusFilter");
        status->setCurrentIndex(1); // admissible
        int admissibleInside = 0;
        for (const Candidate& c : record.candidates)
            admissibleInside += c.status == Candidate::Status::Admissible && pc->accepts(c);
        QCOMPARE(table->rowCount(), admissibleInside);
        status->setCurrentIndex(0);
        QTest::mouseClick(vp, Qt::LeftButton, {}, at(kMaxIter, 0.7));
        QVERIFY(!pc->brush(kMaxIter).has_value());
        QCOMPARE(table->rowCount(), static_cast<int>(record.candidates.size()));
        // A brush over the whole cost axis keeps the admissible settings (the others have no cost),
        // and the title says what is filtered.
        QTest::mousePress(vp, Qt::LeftButton, {}, at(ParallelCoordinates::kCostAxis, -0.05)); // clamped to the ends
        QTest::mouseRelease(vp, Qt::LeftButton, {}, at(ParallelCoordinates::kCostAxis, 1.05));
        QCOMPARE(table->rowCount(), admissible);
        QVERIFY2(pc->chart()->title().contains("cost in ["), qPrintable(pc->chart()->title()));
        pc->clearBrushes();
        QVERIFY(!pc->chart()->title().contains("cost in ["));
        // The selection of the other views is drawn bold, on top.
        const int chosen = admissibleByCost(record.candidates).front()->index;
        w.results()->selectCandidate(chosen);
        QVERIFY(pc->selected().contains(chosen));
        QLineSeries* bold = nullptr;
        for (QAbstractSeries* series : pc->chart()->series())
            if (series->name() == QString::number(chosen))
                bold = qobject_cast<QLineSeries*>(series);
        QVERIFY(bold && bold->pen().widthF() > 3);
        // The Importance tab draws the study's own statistics, one bar pair per component, top down in
        // the component order.
        ImportanceView* imp = w.results()->importance();
        w.results()->tabs()->setCurrentWidget(imp);
        QTest::qWait(50);
        const auto expected = componentImportance(record.candidates, record.study.options.bounds);
        auto* bars = qobject_cast<QHorizontalBarSeries*>(imp->chart()->series().value(0));
        QVERIFY(bars && bars->count() == 2);
        for (int i = 0; i < kNumComponents; ++i) {
            const int row = kNumComponents - 1 - i;
            QCOMPARE(bars->barSets()[0]->at(row), expected[static_cast<size_t>(i)].admission);
            QCOMPARE(bars->barSets()[1]->at(row), expected[static_cast<size_t>(i)].cost);
        }
        QVERIFY(
            std::any_of(expected.begin(), expected.end(), [](const auto& c) { return std::fabs(c.admission) > 0.05; }));
        QVERIFY(imp->findChild<QLabel*>("importanceNote")->text().contains("rank correlation"));
    }

    void everyResultsTabLooksTheSameHeadlessAndOnAnXServer()
    {
        // The screenshots of the README are taken headless (QT_QPA_PLATFORM=offscreen): each results
        // tab must look as it does on a real X server, within antialiasing.
        SKIP_IF_NO_FORK();
#ifdef MPCT_UNDER_ASAN
        QSKIP("under AddressSanitizer the X libraries' allocations are reported in the child");
#endif
        const QString xvfb = QStandardPaths::findExecutable("xvfb-run");
        if (xvfb.isEmpty())
            QSKIP("no xvfb-run (tools/packages.txt has it)");
        const QString path = studyByCommandLine("shots.mpcproj", 10, {});
        QVERIFY(!path.isEmpty());
        const QString app = QString(MPCT_BINARY_DIR) + "/app/mpctuner-workbench";
        for (int tab = 0; tab < 5; ++tab) {
            auto shot = [&](bool x11) {
                const QString file = tmpPath(QString("tab%1-%2.png").arg(tab).arg(x11 ? "x11" : "offscreen"));
                QFile::remove(file);
                QProcess p;
                QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
                env.insert("QT_QPA_PLATFORM", x11 ? "xcb" : "offscreen");
                p.setProcessEnvironment(env);
                const QStringList args{"--project",          path,           "--tab", "3", "--results-tab",
                                       QString::number(tab), "--screenshot", file};
                if (x11)
                    p.start(xvfb, QStringList{"-a", "-s", "-screen 0 1920x1200x24", app} + args);
                else
                    p.start(app, args);
                p.waitForFinished(60000);
                return QImage(file).convertToFormat(QImage::Format_RGB32);
            };
            const QImage headless = shot(false), onScreen = shot(true);
            QVERIFY2(!headless.isNull() && !onScreen.isNull(), qPrintable(QString("tab %1").arg(tab)));
            QCOMPARE(headless.size(), onScreen.size());
            long differ = 0;
            for (int y = 0; y < headless.height(); ++y)
                for (int x = 0; x < headless.width(); ++x) {
                    const QRgb a = headless.pixel(x, y), b = onScreen.pixel(x, y);
                    differ += std::abs(qRed(a) - qRed(b)) > 32 || std::abs(qGreen(a) - qGreen(b)) > 32 ||
                              std::abs(qBlue(a) - qBlue(b)) > 32;
                }
            const long pixels = static_cast<long>(headless.width()) * headless.height();
            QVERIFY2(differ <= pixels / 200,
                     qPrintable(QString("tab %1: %2 of %3 pixels differ").arg(tab).arg(differ).arg(pixels)));
        }
    }

    void damagedProjectsAreRefusedWithoutAborting()
    {
        SKIP_IF_NO_FORK();
        // A finished study with stored closed loops, written by the command line.
        const QString good = studyByCommandLine("good-for-damage.mpcproj", 8, {"--alpha-search", "admissible"});
        QVERIFY(!good.isEmpty());
        struct Damage {
            const char* name;
            const char* sql;
            const char* where; ///< in the message shown
            bool opens;        ///< damage only in what is read later (closed loops)
        } damages[] = {
            {"garbled candidate", "UPDATE candidates SET data = '{\"index\":' WHERE idx = 0",
             "table candidates, study 1, idx 0", false},
            {"garbled options", "UPDATE studies SET options = '[1, 2'", "table studies, id 1: options", false},
            {"garbled scenario", "UPDATE scenarios SET p = 'null' WHERE batch = 0 AND idx = 0",
             "table scenarios, study 1, batch 0, idx 0: p", false},
            {"a billion trials", "UPDATE studies SET options = json_set(options, '$.trials', 1000000000)",
             "trials (--trials) must be in [1, 1000000]", false},
            {"dropped table", "DROP TABLE candidates", "its table 'candidates' is missing", false},
            {"garbled closed loop", "UPDATE trajectories SET data = '{\"t\": [1' ", "table trajectories, study 1",
             true},
            {"closed loop of another shape", "UPDATE trajectories SET data = json_set(data, '$.x[0]', json('[1]'))",
             "a state has 1 values, not 6", true},
            // values that lie, each of its type, each drawn before: refused with their range
            {"closed loop certified to t = -1", "UPDATE trajectories SET data = json_set(data, '$.t_certified', -1)",
             "t_certified -1", true},
            {"closed loop with a budget of -1 s", "UPDATE trajectories SET data = json_set(data, '$.budget', -1)",
             "budget -1", true},
            {"closed loop settled at 1e308 s", "UPDATE trajectories SET data = json_set(data, '$.t_settle', 1e308)",
             "t_settle ", true},
        };
        for (const Damage& d : damages) {
            const QString path = tmpPath("damaged.mpcproj");
            QVERIFY(QFile::copy(good, path));
            sqlite3* db = nullptr;
            QCOMPARE(sqlite3_open(path.toUtf8().constData(), &db), SQLITE_OK);
            QCOMPARE(sqlite3_exec(db, d.sql, nullptr, nullptr, nullptr), SQLITE_OK);
            sqlite3_exec(db, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
            sqlite3_close(db);
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray before = f.readAll();
            f.close();
            MainWindow w(kNoDialogs);
            auto* status = w.statusBar();
            const bool opened = w.openProject(path);
            QCOMPARE(opened, d.opens);
            if (!d.opens) {
                QVERIFY2(status->currentMessage().contains(d.where),
                         qPrintable(QString(d.name) + ": " + status->currentMessage()));
            } else {
                // The study shows; the damaged closed loops are said where they are when asked for.
                const int best = w.results()->selectedCandidate();
                QVERIFY(best >= 0);
                w.results()->reloadTrajectories();
                auto* label = w.results()->findChild<QLabel*>("studyStatus");
                QVERIFY2(label->text().contains(d.where), qPrintable(QString(d.name) + ": " + label->text()));
            }
            w.close();
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(f.readAll() == before, d.name); // nothing written
            f.close();
        }
    }

    void absurdSizesAreAskedAboutBeforeAnythingRuns()
    {
        MainWindow w(kNoDialogs);
        w.studyPanel()->findChild<QSpinBox*>("trials")->setMaximum(1000000);
        w.studyPanel()->findChild<QSpinBox*>("trials")->setValue(1000000);
        w.studyPanel()->findChild<QSpinBox*>("batches")->setValue(30);
        w.saveProjectAs(tmpPath("absurd.mpcproj"));
        const auto before = w.store()->studies().size();
        w.runStudy(); // asked, and (without dialogs) answered no
        QVERIFY(!w.runner()->isRunning());
        QCOMPARE(w.store()->studies().size(), before); // nothing was created
        QVERIFY2(w.statusBar()->currentMessage().contains("closed loops"), qPrintable(w.statusBar()->currentMessage()));
    }

    void theWindowFollowsTheProblemsTimeScaleUnlessTheUserSetIt()
    {
        MainWindow w(kNoDialogs);
        auto* T = w.studyPanel()->findChild<QDoubleSpinBox*>("T");
        QVERIFY(T);
        QVERIFY(w.loadExample("thermal")); // tau = 0.5 min: 25 tau
        QCOMPARE(T->value(), 12.5);
        QCOMPARE(w.studyPanel()->options().eval.sim.T, 12.5);
        QVERIFY(w.loadExample("pvtol")); // tau = 0.02 s: the paper's 0.5 s
        QCOMPARE(T->value(), 0.5);
        T->setValue(0.7); // the user's window stays
        QVERIFY(w.loadExample("cstr"));
        QCOMPARE(T->value(), 0.7);
        // a preset takes the problem's window, in its own time scale
        QVERIFY(w.loadExample("thermal"));
        QTest::mouseClick(w.studyPanel()->findChild<QPushButton*>("presetRecommended"), Qt::LeftButton);
        QCOMPARE(T->value(), 12.5);
    }

    void anExclusionSaysWhatFailedWhereAndByHowMuch()
    {
        const QString path = studyByCommandLine("tight.mpcproj", 4, {"--c-max", "0.001"});
        QVERIFY(!path.isEmpty());
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(path));
        QAbstractItemModel* table = w.results()->table()->model();
        int named = 0;
        for (int r = 0; r < table->rowCount(); ++r) {
            const QString reason = table->index(r, CandidateModel::Reason).data().toString();
            if (!reason.contains(QString("constraints")))
                continue;
            QVERIFY2(reason.contains(" violated by ") && reason.contains(" % at t = ") &&
                         reason.contains("(c_max = 0.1 %)"),
                     qPrintable(reason));
            QVERIFY(table->index(r, CandidateModel::Reason).data(Qt::ToolTipRole).toString().contains("violated by"));
            ++named;
        }
        QVERIFY(named > 0);
    }
};

/// QTEST_MAIN's, plus "--shard I N": only every N-th test function from the I-th (0-based), so
/// that ctest runs the shards side by side (the whole suite is one process otherwise, the
/// longest test of the sanitizer build).
int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    WorkbenchTest test;
    std::vector<QByteArray> names;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--shard") == 0 && i + 2 < argc) {
            const int shard = std::atoi(argv[i + 1]), shards = std::max(1, std::atoi(argv[i + 2]));
            const QMetaObject* mo = test.metaObject();
            int index = 0;
            for (int m = mo->methodOffset(); m < mo->methodCount(); ++m) {
                const QMetaMethod method = mo->method(m);
                const QByteArray name = method.name();
                if (method.methodType() != QMetaMethod::Slot || method.access() != QMetaMethod::Private ||
                    name == "initTestCase" || name == "cleanupTestCase" || name == "init" || name == "cleanup" ||
                    name.endsWith("_data"))
                    continue;
                if (index++ % shards == shard)
                    names.push_back(name);
            }
            i += 2;
            continue;
        }
        args.push_back(argv[i]);
    }
    for (QByteArray& n : names)
        args.push_back(n.data());
    return QTest::qExec(&test, static_cast<int>(args.size()), args.data());
}
#include "WorkbenchTest.moc"
