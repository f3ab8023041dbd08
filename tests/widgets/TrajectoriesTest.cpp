// The closed loops drawn: stored, live, longer, the long run whole.
#include "WorkbenchFixtures.h"

class TrajectoriesTest : public QObject {
    Q_OBJECT
private slots:
    // Every chart keeps a valid range: Qt says "invalid range for value axis: [nan - nan]" otherwise.
    void init() { QTest::failOnWarning(QRegularExpression("invalid range for value axis")); }

    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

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
        record.study.options = smallStudy(4, 2, 2, 3);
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
        // It says which setting it draws (a candidate's, or one phase 1 is trying), and draws the
        // set-points its title promises.
        QVERIFY2(list->item(0)->text().startsWith("live: "), qPrintable(list->item(0)->text()));
        const QString liveCaption = w.results()->findChild<QLabel*>("trajectoriesCaption")->text();
        QVERIFY2(liveCaption.contains("kappa ") && liveCaption.contains("max_iter "), qPrintable(liveCaption));
        QChart* liveStates = w.results()->trajectoryCharts()[0];
        QStringList liveNames;
        for (QAbstractSeries* series : liveStates->series())
            liveNames << series->name();
        QVERIFY2(liveNames.filter("_ref").size() == 3, qPrintable(liveNames.join(", "))); // y, z, theta
        QCOMPARE(liveStates->title(), QString("States (dashed: set-points)"));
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
};

QTEST_MAIN(TrajectoriesTest)
#include "TrajectoriesTest.moc"
