#include "StudiesPanel.h"
#include "Shown.h"

#include "Charts.h"

#include "codec/Differences.h"
#include "session/StudySession.h"
#include "store/ProjectStore.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPushButton>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace mpct::gui {

namespace {

enum Column { Id, Started, Problem, Differs, Status, Certified, Distinct, Duration, kColumns };

/// The two studies of a comparison: one colour and one line style each, the same in both charts.
const QColor kColour[2] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28)};
const Qt::PenStyle kStyle[2] = {Qt::SolidLine, Qt::DashLine};

/// "evaluation.solver: fast / ipopt" read by a user: the stored form's grouping dropped.
QString shortLine(const std::string& line)
{
    QString s = shown(line);
    s.remove(QStringLiteral("evaluation."));
    return s;
}

QString duration(double seconds)
{
    if (seconds < 60)
        return QObject::tr("%1 s").arg(QLocale().toString(seconds, 'f', 1));
    return QObject::tr("%1 min %2 s").arg(static_cast<int>(seconds) / 60).arg(static_cast<int>(seconds) % 60);
}

QValueAxis* axis(const QString& title, double lo, double hi)
{
    auto* a = new QValueAxis();
    a->setTitleText(title);
    a->setRange(lo, hi > lo ? hi : lo + 1);
    a->applyNiceNumbers();
    return a;
}

void clearChart(QChart* c)
{
    c->removeAllSeries();
    for (auto* a : c->axes()) {
        c->removeAxis(a);
        delete a; // removeAxis hands the axis back to us
    }
}

} // namespace

StudiesPanel::StudiesPanel(QWidget* parent) : QWidget(parent)
{
    m_table = new QTableWidget(0, kColumns, this);
    m_table->setObjectName("studyList");
    m_table->setHorizontalHeaderLabels({tr("Study"), tr("Started (UTC)"), tr("Problem"),
                                        tr("Differs from the defaults"), tr("Status"), tr("Certified"), tr("Distinct"),
                                        tr("Time")});
    m_table->horizontalHeaderItem(Certified)->setToolTip(tr("Settings that passed every scenario (so far, for a "
                                                            "study that did not finish)"));
    m_table->horizontalHeaderItem(Distinct)->setToolTip(tr("Distinct settings among them (several candidates can "
                                                           "reach one setting)"));
    m_table->horizontalHeaderItem(Duration)->setToolTip(tr("Wall time over all the sessions that ran it"));
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(Differs, QHeaderView::Stretch);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &StudiesPanel::selectionChanged);

    m_compare = new QPushButton(tr("Compare the two selected"), this);
    m_compare->setObjectName("compareStudies");
    m_compare->setEnabled(false);
    m_compare->setToolTip(tr("Select two studies (Ctrl+click) to overlay their fronts and exclusion curves"));
    connect(m_compare, &QPushButton::clicked, this, [this] {
        const auto rows = m_table->selectionModel()->selectedRows();
        if (rows.size() == 2)
            compare(m_studies[static_cast<size_t>(rows[0].row())].id, m_studies[static_cast<size_t>(rows[1].row())].id);
    });

    m_fronts = makeChart(tr("Certified fronts"));
    m_exclusions = makeChart(tr("Excluded after each batch"));
    for (QChart* c : {m_fronts, m_exclusions})
        c->legend()->setAlignment(Qt::AlignTop); // two entries: above, the charts keep their width
    auto* charts = new QHBoxLayout();
    for (QChart* c : {m_fronts, m_exclusions}) {
        auto* view = new QChartView(c, this);
        view->setRenderHint(QPainter::Antialiasing);
        view->setMinimumSize(300, 220);
        charts->addWidget(view, 1);
    }
    m_differences = new QLabel(tr("Select two studies and press Compare."), this);
    m_differences->setObjectName("studyDifferences");
    m_differences->setWordWrap(true);
    m_differences->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* top = new QHBoxLayout();
    top->addWidget(new QLabel(tr("Click a study to show it; select two to compare them."), this), 1);
    top->addWidget(m_compare);
    auto* l = new QVBoxLayout(this);
    l->addLayout(top);
    l->addWidget(m_table, 1);
    l->addLayout(charts, 2);
    l->addWidget(m_differences);
}

void StudiesPanel::setProject(const ProjectStore* store, long current)
{
    m_filling = true;
    m_studies.clear();
    m_table->setRowCount(0);
    clearChart(m_fronts);
    m_fronts->setTitle(tr("Certified fronts"));
    clearChart(m_exclusions);
    m_differences->setText(tr("Select two studies and press Compare."));
    const StudyOptions defaults = recommendedStudyOptions();
    std::vector<StoredStudy> studies;
    if (store)
        try {
            studies = store->studies();
        } catch (const std::exception&) {
        }
    for (const StoredStudy& s : studies) {
        Listed item;
        item.id = s.id;
        QString why;
        try {
            item.record = loadStudyAsItStands(*store, s.id);
            item.readable = true;
        } catch (const std::exception& e) {
            why = shown(e.what());
            item.record.study = s;
        }
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        auto set = [&](int column, const QString& text, const QString& tip = QString()) {
            auto* cell = new QTableWidgetItem(text);
            cell->setToolTip(tip.isEmpty() ? text : tip);
            m_table->setItem(row, column, cell);
        };
        set(Id, QString::number(s.id));
        set(Started, shown(s.started).replace('T', ' ').left(19));
        set(Status, s.status == StudyStatus::Finished      ? tr("finished")
                    : s.status == StudyStatus::Interrupted ? tr("interrupted")
                                                           : tr("running or stopped"));
        set(Duration, duration(s.wallSeconds));
        if (!item.readable) {
            set(Problem, tr("(cannot be read)"), why);
            set(Differs, why);
            m_studies.push_back(std::move(item));
            continue;
        }
        set(Problem, shown(item.record.problem.name));
        // The defaults as a study starts with them: the launch gives it this machine's profiles
        // (measured where it ran), which are then no choice of the user's to list.
        StudyOptions base = defaults;
        const std::vector<DeviceProfile>& devices = s.options.eval.devices;
        if (!devices.empty() && std::all_of(devices.begin(), devices.end(),
                                            [&](const DeviceProfile& d) { return d.processor == s.machine; }))
            base.eval.devices = devices;
        const std::vector<std::string> diff = codec::differences(base, s.options);
        QStringList lines;
        for (const std::string& d : diff)
            lines << shortLine(d);
        QString shown = diff.empty() ? tr("(the defaults)") : lines.mid(0, 2).join("; ");
        if (lines.size() > 2)
            shown += tr(" (+%1 more)").arg(lines.size() - 2);
        set(Differs, shown, lines.join("\n"));
        const auto admissible = admissibleByCost(item.record.candidates);
        const bool finished = s.status == StudyStatus::Finished;
        set(Certified, finished ? QString::number(admissible.size()) : tr("%1 so far").arg(admissible.size()));
        set(Distinct, QString::number(distinctSettings(admissible).size()));
        m_studies.push_back(std::move(item));
        if (s.id == current)
            m_table->selectRow(row);
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setSectionResizeMode(Differs, QHeaderView::Stretch);
    m_filling = false;
    m_compare->setEnabled(false);
}

const StudiesPanel::Listed* StudiesPanel::find(long id) const
{
    for (const Listed& s : m_studies)
        if (s.id == id)
            return s.readable ? &s : nullptr;
    return nullptr;
}

void StudiesPanel::selectionChanged()
{
    const auto rows = m_table->selectionModel()->selectedRows();
    m_compare->setEnabled(rows.size() == 2 && find(m_studies[static_cast<size_t>(rows[0].row())].id) &&
                          find(m_studies[static_cast<size_t>(rows[1].row())].id));
    if (!m_filling && rows.size() == 1) {
        const Listed& s = m_studies[static_cast<size_t>(rows[0].row())];
        if (s.readable)
            emit studyChosen(s.id);
    }
}

bool StudiesPanel::compare(long a, long b)
{
    const Listed* pair[2] = {find(a), find(b)};
    if (!pair[0] || !pair[1])
        return false;
    clearChart(m_fronts);
    clearChart(m_exclusions);
    double loadMax = 0, costMin = 1e300, costMax = -1e300, shareMax = 0;
    int batches = 1;
    bool allFinished = true;
    std::vector<QAbstractSeries*> fronts, curves;
    for (int k = 0; k < 2; ++k) {
        const StudyRecord& r = pair[k]->record;
        const bool finished = r.study.status == StudyStatus::Finished;
        allFinished = allFinished && finished;
        // An unfinished study's front is only what passed the batches run so far.
        const QString name =
            finished ? tr("study %1").arg(r.study.id) : tr("study %1 (unfinished: so far)").arg(r.study.id);
        QPen pen(kColour[k]);
        pen.setWidthF(2.0);
        pen.setStyle(kStyle[k]);
        // The front: for each load, the cheapest certified setting (lowest load first).
        auto* line = new QLineSeries();
        line->setName(name);
        line->setPen(pen);
        auto* points = new QScatterSeries();
        points->setName(tr("%1, its settings").arg(name));
        points->setColor(kColour[k]);
        points->setMarkerSize(8);
        for (const Candidate* c : certifiedFront(r.candidates)) {
            line->append(c->load(), c->meanCost());
            points->append(c->load(), c->meanCost());
            loadMax = std::max(loadMax, c->load());
            costMin = std::min(costMin, c->meanCost());
            costMax = std::max(costMax, c->meanCost());
        }
        fronts.push_back(line);
        fronts.push_back(points);
        // The exclusion curve, as a share of the study's candidates: a front study has more.
        auto* curve = new QLineSeries();
        curve->setName(name);
        curve->setPen(pen);
        const double n = std::max<size_t>(1, r.candidates.size());
        for (size_t i = 0; i < r.excludedAfterBatch.size(); ++i) {
            curve->append(static_cast<double>(i + 1), 100.0 * r.excludedAfterBatch[i] / n);
            shareMax = std::max(shareMax, 100.0 * r.excludedAfterBatch[i] / n);
        }
        batches = std::max(batches, static_cast<int>(r.excludedAfterBatch.size()));
        curves.push_back(curve);
    }
    m_fronts->setTitle(allFinished ? tr("Certified fronts")
                                   : tr("Fronts (an unfinished study's: so far, not certified)"));
    if (costMin > costMax) {
        costMin = 0;
        costMax = 1;
    }
    auto* loadAxis = axis(tr("load: worst solve time / budget"), 0, loadMax * 1.05);
    auto* costAxis = axis(tr("mean closed-loop cost"), std::max(0.0, costMin - 0.05 * (costMax - costMin)),
                          costMax + 0.05 * (costMax - costMin));
    m_fronts->addAxis(loadAxis, Qt::AlignBottom);
    m_fronts->addAxis(costAxis, Qt::AlignLeft);
    for (QAbstractSeries* s : fronts) {
        m_fronts->addSeries(s);
        s->attachAxis(loadAxis);
        s->attachAxis(costAxis);
        if (qobject_cast<QScatterSeries*>(s)) // the points belong to their line's legend entry
            for (QLegendMarker* m : m_fronts->legend()->markers(s))
                m->setVisible(false);
    }
    auto* batchAxis = new QValueAxis();
    batchAxis->setTitleText(tr("batch"));
    batchAxis->setRange(1, std::max(2, batches));
    // One tick per batch while they fit, else round steps: never two ticks with one label.
    if (batches <= 11)
        batchAxis->setTickCount(std::max(2, batches));
    else
        batchAxis->applyNiceNumbers();
    integerLabels(batchAxis);
    auto* shareAxis = axis(tr("excluded [% of candidates]"), 0, std::max(1.0, shareMax));
    m_exclusions->addAxis(batchAxis, Qt::AlignBottom);
    m_exclusions->addAxis(shareAxis, Qt::AlignLeft);
    for (QAbstractSeries* s : curves) {
        m_exclusions->addSeries(s);
        s->attachAxis(batchAxis);
        s->attachAxis(shareAxis);
    }
    const std::vector<std::string> diff =
        codec::differences(pair[0]->record.study.options, pair[1]->record.study.options);
    QStringList lines;
    for (const std::string& d : diff)
        lines << shortLine(d);
    if (pair[0]->record.stored.hash != pair[1]->record.stored.hash)
        lines.prepend(tr("problem: %1 / %2 (other texts)")
                          .arg(shown(pair[0]->record.problem.name), shown(pair[1]->record.problem.name)));
    m_differences->setText(lines.isEmpty() ? tr("Studies %1 / %2: the same options and problem.").arg(a).arg(b)
                                           : tr("Studies %1 / %2 differ in:\n%3").arg(a).arg(b).arg(lines.join("\n")));
    return true;
}

} // namespace mpct::gui
