// The results: the table, the certificate, the trade-off, the parallel coordinates, numbers in French.
#include "WorkbenchFixtures.h"

class ResultsViewsTest : public QObject {
    Q_OBJECT
private slots:
    // Every chart keeps a valid range: Qt says "invalid range for value axis: [nan - nan]" otherwise.
    void init() { QTest::failOnWarning(QRegularExpression("invalid range for value axis")); }

    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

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
            StudyOptions o = smallStudy(4, 2, 2, 2);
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
            if (s->name() == "certified")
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
        // The setting as a person reads it, not the raw string of every digit.
        QVERIFY2(tip.contains(settingText(front.front()->pi)) && !tip.contains("rho_f="), qPrintable(tip));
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
        // The next export offers the same format in the same folder, and a default name follows
        // the format.
        ExportDialog again(*w.store(), w.studyId(), front.back()->index, false);
        auto* formatAgain = again.findChild<QComboBox*>("exportFormat");
        auto* pathAgain = again.findChild<QLineEdit*>("exportPath");
        QCOMPARE(formatAgain->currentData().toInt(), static_cast<int>(ExportFormat::IndicatorsCsv));
        QCOMPARE(QFileInfo(pathAgain->text()).absolutePath(), QFileInfo(csv).absolutePath());
        formatAgain->setCurrentIndex(formatAgain->findData(static_cast<int>(ExportFormat::Controller)));
        QCOMPARE(QFileInfo(pathAgain->text()).fileName(), QString("controller"));
        QCOMPARE(QFileInfo(pathAgain->text()).absolutePath(), QFileInfo(csv).absolutePath());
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
            // The trade-off's axis is a column too: load = C_RT + 1, sorted as a number.
            const double load = m->index(r, CandidateModel::Load).data(Qt::UserRole).toDouble();
            const double worstCRT = m->index(r, CandidateModel::CRT).data(Qt::UserRole).toDouble();
            QCOMPARE(load, worstCRT + 1.0);
            QVERIFY2(comma.match(m->index(r, CandidateModel::Load).data().toString()).hasMatch(),
                     qPrintable(m->index(r, CandidateModel::Load).data().toString()));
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

QTEST_MAIN(ResultsViewsTest)
#include "ResultsViewsTest.moc"
