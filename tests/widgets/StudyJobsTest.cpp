// The study panel and the jobs it starts: runs, pauses, cancels, calibrations, re-certifications.
#include "WorkbenchFixtures.h"

class StudyJobsTest : public QObject {
    Q_OBJECT
private slots:
    // Every chart keeps a valid range: Qt says "invalid range for value axis: [nan - nan]" otherwise.
    void init() { QTest::failOnWarning(QRegularExpression("invalid range for value axis")); }

    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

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
            // What does not depend on the machine's load (its latency is measured by
            // bench/gui_latency, not asserted): the study's work runs on a thread of its own, its
            // reports reach the window through its event loop, and that loop turns while it runs.
            int ticksWhileRunning = 0;
            QTimer beat;
            connect(&beat, &QTimer::timeout, [&] { ticksWhileRunning += w.runner()->isRunning(); });
            beat.start(20);
            QSet<QThread*> reportedFrom, receivedOn;
            connect(
                w.runner(), &JobRunner::batchFinished, this,
                [&](int, int) { reportedFrom << QThread::currentThread(); }, Qt::DirectConnection);
            connect(w.runner(), &JobRunner::batchFinished, this,
                    [&](int, int) { receivedOn << QThread::currentThread(); });
            QSignalSpy done(&w, &MainWindow::studyFinished);
            QSignalSpy batches(w.runner(), &JobRunner::batchFinished);
            w.runAction()->trigger();
            QVERIFY(w.runner()->isRunning());
            QVERIFY(done.wait(180000));
            beat.stop();
            QVERIFY(!reportedFrom.isEmpty() && !reportedFrom.contains(QThread::currentThread()));
            QCOMPARE(receivedOn, QSet<QThread*>{QThread::currentThread()});
            QVERIFY2(ticksWhileRunning > 0, "the window's event loop did not turn while the study ran");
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
        // The interrupted study's work time is recorded, and a resume counts on from it.
        const double before = w.store()->study(id).wallSeconds;
        QVERIFY2(before > 0.0, "an interrupted study records the time of what it did");
        w.resumeStudy();
        QVERIFY(w.results()->workSeconds() >= before);
        QVERIFY(done.wait(180000));
        QVERIFY(w.store()->study(id).status == StudyStatus::Finished);
        QVERIFY(w.store()->study(id).wallSeconds >= before);
        QVERIFY(w.store()->evaluationCount(id) >= storedBefore);
        QCOMPARE(w.results()->model()->rowCount(), 6);
        QVERIFY(w.store()->study(id).options.workOrder == WorkOrder::Learned);
    }

    // While a study runs, and once it is interrupted, no view claims what is not certified yet:
    // the previous study's certificate is gone from the header the moment Run starts, rows and
    // the trade-off say "passed so far", Export waits for a finished study.
    void aStudyClaimsNothingUntilItIsCertified()
    {
        MainWindow w(kNoDialogs);
        QVERIFY(w.saveProjectAs(tmpPath("gui_claims.mpcproj")));
        configureSmallStudy(w);
        QSignalSpy done(&w, &MainWindow::studyFinished);
        w.runAction()->trigger();
        QVERIFY(done.wait(180000));
        auto* certificate = w.results()->findChild<QLabel*>("certificate");
        auto* exportAction = w.findChild<QAction*>("exportAction");
        QVERIFY2(!certificate->isHidden() && certificate->text().startsWith("Certificate:"),
                 qPrintable(certificate->text()));
        QVERIFY(exportAction->isEnabled());
        auto statusWords = [&] {
            QSet<QString> words;
            for (int r = 0; r < w.results()->model()->rowCount(); ++r)
                words << w.results()->model()->index(r, CandidateModel::Status).data().toString();
            return words;
        };
        QVERIFY2(statusWords().contains("certified") && !statusWords().contains("passed so far"),
                 qPrintable(QStringList(statusWords().values()).join(", ")));

        QSignalSpy progress(w.runner(), &JobRunner::progress);
        w.runAction()->trigger();
        QVERIFY2(certificate->isHidden() && certificate->text().isEmpty(), qPrintable(certificate->text()));
        QVERIFY(!exportAction->isEnabled());
        QVERIFY(progress.wait(60000));
        QVERIFY(certificate->isHidden());
        w.cancelStudy();
        QVERIFY(done.wait(30000));
        QVERIFY(w.store()->study(w.studyId()).status == StudyStatus::Interrupted);
        QVERIFY(certificate->isHidden());
        QVERIFY(!exportAction->isEnabled());
        QVERIFY(!statusWords().contains("certified"));
        for (QAbstractSeries* s : w.results()->tradeOffChart()->series())
            QVERIFY2(!s->name().contains("certified front"), qPrintable(s->name()));
        // The status filter keeps the surviving rows whatever they are called now.
        auto* filter = w.results()->findChild<QComboBox*>("statusFilter");
        filter->setCurrentIndex(1);
        int surviving = 0;
        for (const Candidate& c : w.results()->model()->candidates())
            surviving += c.status == Candidate::Status::Admissible;
        QCOMPARE(w.results()->table()->model()->rowCount(), surviving);
        filter->setCurrentIndex(0);
    }

    // Paused time is not work: the elapsed time shown stands still while the study is paused.
    void pausedTimeIsNotCountedAsElapsed()
    {
        ResultsPanel panel;
        const Document doc = readDocument(pvtolText(), "pvtol.toml");
        QVERIFY(doc.problem);
        panel.beginStudy(*doc.problem, smallStudy(4, 2, 2, 1), 100.0);
        QVERIFY(panel.workSeconds() >= 100.0);
        panel.setPaused(true);
        const double atPause = panel.workSeconds();
        QTest::qWait(300);
        QVERIFY2(panel.workSeconds() - atPause < 0.2,
                 qPrintable(QString("%1 s counted during a 0.3 s pause").arg(panel.workSeconds() - atPause)));
        panel.setPaused(false);
        QTest::qWait(50);
        QVERIFY(panel.workSeconds() > atPause);
    }

    // The calculator counts what the certificate will: with the front search every setting that
    // enters phase 2 (up to one per grid point per sigma), and it says when the sizes fall short.
    void theCalculatorCountsTheFrontsSettingsAndSaysWhenEtaIsOutOfReach()
    {
        StudyPanel panel(false);
        panel.findChild<QSpinBox*>("trials")->setValue(50);
        panel.findChild<QSpinBox*>("batches")->setValue(10);
        panel.findChild<QSpinBox*>("batchSize")->setValue(10);
        panel.findChild<QDoubleSpinBox*>("eta")->setValue(0.05);
        auto* search = panel.findChild<QComboBox*>("alphaSearch");
        search->setCurrentIndex(search->findData(static_cast<int>(AlphaSearch::Admissible)));
        auto* label = panel.findChild<QLabel*>("certificate");
        QVERIFY2(!label->text().contains("front search"), qPrintable(label->text()));
        QVERIFY2(label->text().contains("Short of eta"), qPrintable(label->text())); // 100 scenarios, 50 trials
        search->setCurrentIndex(search->findData(static_cast<int>(AlphaSearch::Front)));
        StudyOptions o = panel.options();
        QCOMPARE(panel.mostCertifiedTrials(), static_cast<int>(o.maxCandidates()));
        QVERIFY(panel.mostCertifiedTrials() > 50);
        QVERIFY2(label->text().contains(QString("up to %1").arg(o.maxCandidates())), qPrintable(label->text()));
        QVERIFY2(label->text().contains("Short of eta"), qPrintable(label->text()));
        // Sized from (eta, delta), the batches reach eta for the most settings the front may count.
        panel.sizeFromCertificate();
        const long have = static_cast<long>(panel.findChild<QSpinBox*>("batches")->value()) * 10;
        QVERIFY(have >= scenariosNeeded(panel.mostCertifiedTrials(), 0.05, 1e-3, 0, CertificationBound::Conservative));
        QVERIFY2(!label->text().contains("Short of eta"), qPrintable(label->text()));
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
};

QTEST_MAIN(StudyJobsTest)
#include "StudyJobsTest.moc"
