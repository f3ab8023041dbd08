// The problem editor and the search space: what the user edits before a study.
#include "WorkbenchFixtures.h"

class ProblemViewsTest : public QObject {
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

    // Each component's pi_i(alpha) in a colour of its own (the chart theme's repeat after five).
    void eachComponentHasItsOwnColour()
    {
        MainWindow w(kNoDialogs);
        QSet<QRgb> colours;
        const auto series = w.searchSpace()->chart()->series();
        for (QAbstractSeries* s : series)
            colours << qobject_cast<QLineSeries*>(s)->color().rgb();
        QCOMPARE(colours.size(), static_cast<int>(series.size()));
        QVERIFY(series.size() >= 7);
    }

    void boundAndShapeSlidersMoveTheBoxesAndTheChart()
    {
        MainWindow w(kNoDialogs);
        w.show();
        w.flow()->setCurrentIndex(1); // the search space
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

    // The window fits a 1280x800 screen with room for its title bar and a panel: the long forms
    // (search space, study) scroll instead of widening it.
    void theWindowFitsA1280x800Screen()
    {
        MainWindow w(kNoDialogs);
        w.resize(1280, 800);
        w.show();
        QVERIFY2(w.minimumSizeHint().width() <= 1280 && w.minimumSizeHint().height() <= 740,
                 qPrintable(QString("%1x%2").arg(w.minimumSizeHint().width()).arg(w.minimumSizeHint().height())));
        for (int tab = 0; tab < w.flow()->count(); ++tab) {
            w.flow()->setCurrentIndex(tab);
            QCOMPARE(w.width(), 1280);
        }
    }

    // A log scale over a range that starts at 0 is refused with its reason, and the chart is
    // not fed the NaN that log(0) would give: that curve simply has no points.
    void aLogScaleFromZeroDrawsNoNaN()
    {
        MainWindow w(kNoDialogs);
        SearchSpacePanel* s = w.searchSpace();
        s->findChild<QCheckBox*>("logPenalties")->setChecked(true);
        qobject_cast<QDoubleSpinBox*>(s->minControl(kRhoF))->setValue(0.0);
        QVERIFY(!w.runAction()->isEnabled());
        for (QAbstractSeries* series : s->chart()->series())
            if (auto* line = qobject_cast<QXYSeries*>(series))
                for (const QPointF& p : line->points())
                    QVERIFY2(std::isfinite(p.x()) && std::isfinite(p.y()), qPrintable(line->name()));
        QVERIFY(pointsOf(s->chart(), kRhoF).isEmpty());
        QVERIFY(!pointsOf(s->chart(), kKappa).isEmpty());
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
};

QTEST_MAIN(ProblemViewsTest)
#include "ProblemViewsTest.moc"
