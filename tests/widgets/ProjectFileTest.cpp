// The project file as the window opens, saves and reopens it, damaged ones included.
#include "WorkbenchFixtures.h"

class ProjectFileTest : public QObject {
    Q_OBJECT
private slots:
    // Every chart keeps a valid range: Qt says "invalid range for value axis: [nan - nan]" otherwise.
    void init() { QTest::failOnWarning(QRegularExpression("invalid range for value axis")); }

    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // A study stopped after two batches of phase 2, reopened: the window shows where it stands
    // from the stored evaluations (the candidates are only written at the end), not an empty study.
    void anInterruptedStudyReopensWithWhatIsStored()
    {
        const QString proj = tmpPath("gui_interrupted.mpcproj");
        StudyResult stopped;
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            auto session = StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallStudy(8, 5, 2, 4));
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
            QCOMPARE(shown, c.status == Candidate::Status::Excluded ? QString("excluded") : QString("passed so far"));
        }
        // Nothing claims a certificate: the trade-off's front is "so far", Export is disabled.
        QStringList names;
        for (QAbstractSeries* s : w.results()->tradeOffChart()->series())
            names << s->name();
        QVERIFY2(names.contains("front so far (not certified yet)") && names.contains("passed so far") &&
                     !names.contains("certified front"),
                 qPrintable(names.join(", ")));
        auto* exportAction = w.findChild<QAction*>("exportAction");
        QVERIFY(exportAction && !exportAction->isEnabled());
        QVERIFY2(exportAction->toolTip().contains("finished study"), qPrintable(exportAction->toolTip()));
        auto* resume = w.findChild<QAction*>("resumeAction");
        QVERIFY(resume && resume->isEnabled());
        QVERIFY2(w.results()->findChild<QLabel*>("certificate")->isHidden(), "no certificate for an unfinished study");
    }

    // In French, the buttons Qt draws itself (the quit question's Save, Discard, Cancel) are
    // French too: Qt's translations are part of the set-up.
    void theFrenchInterfaceTranslatesQtsOwnButtons()
    {
        const auto translations = installTranslations(QLocale(QLocale::French, QLocale::France));
        QDialogButtonBox box(QDialogButtonBox::Save | QDialogButtonBox::Discard | QDialogButtonBox::Cancel);
        QCOMPARE(box.button(QDialogButtonBox::Save)->text(), QString("Enregistrer"));
        QCOMPARE(box.button(QDialogButtonBox::Cancel)->text(), QString("Annuler"));
        QVERIFY2(box.button(QDialogButtonBox::Discard)->text() != "Discard",
                 qPrintable(box.button(QDialogButtonBox::Discard)->text()));
    }

    // Quitting with edits that are not in the project asks: Cancel keeps the window, Save stores
    // the text, Discard drops it.
    void unsavedEditsAskBeforeQuitting()
    {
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
        answerTheNextQuestion(QMessageBox::Cancel);
        QVERIFY(!w.close());
        QVERIFY(w.isVisible());
        answerTheNextQuestion(QMessageBox::Save);
        QVERIFY(w.close());
        QVERIFY(w.store()->problems().back().text.find("# an edit") != std::string::npos);
        w.show();
        text->insertPlainText("# dropped\n");
        const size_t stored = w.store()->problems().size();
        answerTheNextQuestion(QMessageBox::Discard);
        QVERIFY(w.close());
        QCOMPARE(w.store()->problems().size(), stored);
    }

    // An edit saved on quit is what the project reopens with, and what its next study runs: the
    // editor showed the study's text before, and the saved edit was lost.
    void anEditSavedOnQuitIsWhatReopensAndWhatTheNextStudyRuns()
    {
        const QString proj = tmpPath("gui_saved_on_quit.mpcproj");
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallStudy(4, 2, 2, 3))
                ->run(SessionOptions{}, nullptr);
        }
        {
            MainWindow w; // with its dialogs: Save is answered on quit
            w.show();
            QVERIFY(w.openProject(proj));
            QPlainTextEdit* text = w.editor()->textEdit();
            text->moveCursor(QTextCursor::End);
            text->insertPlainText("\n# saved on quit\n");
            answerTheNextQuestion(QMessageBox::Save);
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

    // "Differs from the defaults" lists what the user chose: a device profile measured on the
    // machine the study ran on is what the launch gives by default, one measured elsewhere is not.
    void theDefaultDeviceIsNoDifference()
    {
        const QString proj = tmpPath("gui_devices.mpcproj");
        const DeviceProfile shipped =
            readDeviceProfile(std::string(MPCT_SOURCE_DIR) + "/resources/devices/pvtol.fast.device.toml");
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            StudyOptions o = smallStudy(4, 2, 2, 3);
            o.eval.solverKind = SolverKind::Fast;
            DeviceProfile here = shipped;
            here.processor = machineDescription(); // this machine's, as the launch calibrates it
            o.eval.devices = {here};
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", o)->run(SessionOptions{}, nullptr);
            DeviceProfile elsewhere = shipped;
            elsewhere.processor = "rig, ARM Cortex-A53, 4 cores"; // measured on a target: the user's choice
            o.eval.devices = {elsewhere};
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", o)->run(SessionOptions{}, nullptr);
        }
        MainWindow w(kNoDialogs);
        QVERIFY(w.openProject(proj));
        QTableWidget* list = w.studies()->table();
        QCOMPARE(list->rowCount(), 2);
        QVERIFY2(!list->item(0, 3)->toolTip().contains("devices"), qPrintable(list->item(0, 3)->toolTip()));
        QVERIFY2(list->item(1, 3)->toolTip().contains("devices"), qPrintable(list->item(1, 3)->toolTip()));
    }

    // A project of two studies: both listed with what differs, a click shows one, and the two
    // compared overlay their fronts and exclusion curves and list the options they differ in.
    void theStudyListSwitchesStudiesAndComparesTwo()
    {
        const QString proj = tmpPath("gui_two_studies.mpcproj");
        {
            auto store = ProjectStore::open(proj.toStdString(), ProjectStore::Mode::Create);
            const std::string text = pvtolText();
            StudyOptions o = smallStudy(6, 3, 2, 3);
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
            StudySession::create(store.get(), pvtolText(), "pvtol.toml", smallStudy(2, 2, 1, 1))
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
};

QTEST_MAIN(ProjectFileTest)
#include "ProjectFileTest.moc"
