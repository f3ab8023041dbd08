#include "SearchSpacePanel.h"
#include "Charts.h"
#include "Shown.h"

#include "design/Study.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace mpct::gui {

namespace {

/// Steps by factors of ten^(1/4): the natural way to move a penalty weight.
class LogSpinBox : public QDoubleSpinBox {
public:
    explicit LogSpinBox(QWidget* p) : QDoubleSpinBox(p)
    {
        setDecimals(3);
        setRange(1e-6, 1e12);
    }
    void stepBy(int steps) override { setValue(value() * std::pow(10.0, 0.25 * steps)); }
    QString textFromValue(double v) const override { return QLocale().toString(v, 'g', 4); }
};

double valueOf(const QAbstractSpinBox* b)
{
    if (auto* i = qobject_cast<const QSpinBox*>(b))
        return i->value();
    return static_cast<const QDoubleSpinBox*>(b)->value();
}

void setValueOf(QAbstractSpinBox* b, double v)
{
    if (auto* i = qobject_cast<QSpinBox*>(b))
        i->setValue(static_cast<int>(v));
    else
        static_cast<QDoubleSpinBox*>(b)->setValue(v);
}

/// Where a component's sliders range: integers step by one, the penalties on a log scale.
struct SliderDomain {
    double lo, hi;
    bool log, integer;
};

SliderDomain domainOf(int component)
{
    switch (component) {
    case kKappa: return {1, 50, false, true};
    case kMu: return {0, 1, false, false};
    case kNPred:
    case kNCtr:
    case kMaxIter: return {1, 100, false, true};
    case kRhoF: return {1e-3, 1e9, true, false};
    case kRhoCstr: return {1e-3, 1e12, true, false};
    }
    return {0, 1, false, false};
}

constexpr int kSliderSteps = 1000; ///< positions of a real-valued slider

/// A slider that moves `box` and follows it: a drag sets the box (whose own signal redraws the
/// chart), a typed value moves the handle without a second round trip.
QSlider* linkedSlider(QWidget* parent, QAbstractSpinBox* box, SliderDomain d)
{
    auto* slider = new QSlider(Qt::Horizontal, parent);
    slider->setObjectName(box->objectName() + "_slider");
    slider->setRange(d.integer ? static_cast<int>(d.lo) : 0, d.integer ? static_cast<int>(d.hi) : kSliderSteps);
    auto toSlider = [d](double v) {
        if (d.integer)
            return static_cast<int>(std::lround(std::clamp(v, d.lo, d.hi)));
        const double t =
            d.log ? (std::log10(std::clamp(v, d.lo, d.hi)) - std::log10(d.lo)) / (std::log10(d.hi) - std::log10(d.lo))
                  : (std::clamp(v, d.lo, d.hi) - d.lo) / (d.hi - d.lo);
        return static_cast<int>(std::lround(t * kSliderSteps));
    };
    auto fromSlider = [d](int pos) {
        if (d.integer)
            return static_cast<double>(pos);
        const double t = static_cast<double>(pos) / kSliderSteps;
        // a log slider lands on 3 significant digits, as one would type them
        const double v = d.log ? std::pow(10.0, std::log10(d.lo) + t * (std::log10(d.hi) - std::log10(d.lo)))
                               : d.lo + t * (d.hi - d.lo);
        if (!d.log)
            return v;
        const double mag = std::pow(10.0, std::floor(std::log10(v)) - 2);
        return std::round(v / mag) * mag;
    };
    auto follow = [slider, box, toSlider] {
        const QSignalBlocker block(slider);
        slider->setValue(toSlider(valueOf(box)));
    };
    if (auto* i = qobject_cast<QSpinBox*>(box))
        QObject::connect(i, qOverload<int>(&QSpinBox::valueChanged), slider, follow);
    else
        QObject::connect(static_cast<QDoubleSpinBox*>(box), qOverload<double>(&QDoubleSpinBox::valueChanged), slider,
                         follow);
    QObject::connect(slider, &QSlider::valueChanged, box,
                     [box, fromSlider](int pos) { setValueOf(box, fromSlider(pos)); });
    follow();
    slider->setEnabled(box->isEnabled());
    slider->setToolTip(box->toolTip());
    return slider;
}

double componentValue(const DesignVector& p, int i)
{
    switch (i) {
    case kKappa: return p.kappa;
    case kMu: return p.mu_d;
    case kNPred: return p.N_pred;
    case kNCtr: return p.n_ctr;
    case kRhoF: return p.rho_f;
    case kRhoCstr: return p.rho_cstr;
    case kMaxIter: return p.max_iter;
    }
    return 0;
}

} // namespace

QGridLayout* SearchSpacePanel::componentGrid()
{
    auto* grid = new QGridLayout();
    grid->addWidget(new QLabel(tr("Component")), 0, 0);
    grid->addWidget(new QLabel(tr("Lower bound")), 0, 1);
    grid->addWidget(new QLabel(tr("Upper bound")), 0, 2);
    grid->addWidget(new QLabel(tr("Shape sigma")), 0, 3);
    grid->addWidget(new QLabel(tr("Lower / upper bound")), 0, 4);
    grid->addWidget(new QLabel(tr("Shape")), 0, 5);
    const QStringList labels{
        tr("kappa (updating period / tau)"), tr("mu_d (prediction precision)"), tr("N_pred (horizon)"),
        tr("n_ctr (control instants)"),      tr("rho_f (terminal weight)"),     tr("rho_cstr (constraint weight)"),
        tr("max_iter (solver iterations)")};
    for (int i = 0; i < kNumComponents; ++i)
        addComponentRow(grid, i, labels[i]);
    grid->setColumnStretch(4, 2);
    grid->setColumnStretch(5, 1);
    return grid;
}

void SearchSpacePanel::addComponentRow(QGridLayout* grid, int i, const QString& label)
{
    grid->addWidget(new QLabel(label), i + 1, 0);
    for (int side = 0; side < 2; ++side) {
        QAbstractSpinBox* box;
        if (i == kMu) {
            auto* d = new QDoubleSpinBox(this);
            d->setRange(0, 1);
            d->setSingleStep(0.05);
            d->setDecimals(2);
            box = d;
        } else if (i == kRhoF || i == kRhoCstr) {
            box = new LogSpinBox(this);
        } else {
            auto* s = new QSpinBox(this);
            s->setRange(1, 500);
            box = s;
        }
        box->setObjectName(QString("%1_%2").arg(componentName(i), side ? "max" : "min"));
        (side ? m_max : m_min)[static_cast<size_t>(i)] = box;
        if (i == kNCtr && side == 1) {
            box->setEnabled(false); // n_ctr's upper bound is N_pred(alpha)
            box->setToolTip(tr("n_ctr rises from n_ctr_min to N_pred(alpha)"));
        }
        grid->addWidget(box, i + 1, 1 + side);
        if (auto* s = qobject_cast<QSpinBox*>(box))
            connect(s, qOverload<int>(&QSpinBox::valueChanged), this, &SearchSpacePanel::updateChart);
        else
            connect(static_cast<QDoubleSpinBox*>(box), qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                    &SearchSpacePanel::updateChart);
    }
    auto* sg = new QSpinBox(this);
    sg->setObjectName(QString("%1_sigma").arg(componentName(i)));
    sg->setRange(-10, 10);
    sg->setValue(1);
    sg->setToolTip(tr("sigma > 0: pi rises slowly then fast (alpha^sigma); sigma < 0: fast then slowly"));
    connect(sg, qOverload<int>(&QSpinBox::valueChanged), this, [this, sg](int v) {
        if (v == 0) // 0 is not a shape: skip over it in the direction of travel
            sg->setValue(sg->property("last").toInt() > 0 ? -1 : 1);
        sg->setProperty("last", sg->value());
        updateChart();
    });
    sg->setProperty("last", 1);
    m_sigma[static_cast<size_t>(i)] = sg;
    grid->addWidget(sg, i + 1, 3);
    // Sliders beside the boxes: the range of the bounds (two linked handles) and the shape.
    auto* range = new QVBoxLayout();
    range->setSpacing(0);
    for (QAbstractSpinBox* b : {m_min[static_cast<size_t>(i)], m_max[static_cast<size_t>(i)]})
        range->addWidget(linkedSlider(this, b, domainOf(i)));
    grid->addLayout(range, i + 1, 4);
    auto* shape = linkedSlider(this, sg, {-10, 10, false, true});
    shape->setMinimumWidth(120);
    m_shapeSliders[static_cast<size_t>(i)] = shape;
    grid->addWidget(shape, i + 1, 5);
}

QHBoxLayout* SearchSpacePanel::shapeOptions()
{
    m_sigmaMax = new QSpinBox(this);
    m_sigmaMax->setObjectName("sigma_max");
    m_sigmaMax->setRange(1, 20);
    m_logPenalties = new QCheckBox(tr("Interpolate rho_f and rho_cstr on a log scale"), this);
    m_logPenalties->setObjectName("logPenalties");
    auto* extra = new QHBoxLayout();
    extra->addWidget(new QLabel(tr("sigma_max")));
    extra->addWidget(m_sigmaMax);
    extra->addWidget(m_logPenalties);
    extra->addStretch();
    connect(m_sigmaMax, qOverload<int>(&QSpinBox::valueChanged), this, &SearchSpacePanel::updateChart);
    connect(m_sigmaMax, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
        for (QSlider* s : m_shapeSliders)
            s->setRange(-v, v);
        for (QSpinBox* s : m_sigma)
            s->setRange(-v, v);
    });
    connect(m_logPenalties, &QCheckBox::toggled, this, &SearchSpacePanel::updateChart);

    auto* reset = new QPushButton(tr("Reset bounds"), this);
    reset->setObjectName("resetBounds");
    reset->setToolTip(tr("The bounds and shapes of the defaults (the Recommended preset)"));
    extra->addWidget(reset);
    connect(reset, &QPushButton::clicked, this, &SearchSpacePanel::resetBounds);
    return extra;
}

QHBoxLayout* SearchSpacePanel::samplingRow()
{
    auto* sample = new QHBoxLayout();
    m_sampleCount = new QSpinBox(this);
    m_sampleCount->setRange(1, 200);
    m_sampleCount->setValue(20);
    m_sampleComponent = new QComboBox(this);
    for (int i = 0; i < kNumComponents; ++i)
        m_sampleComponent->addItem(componentName(i));
    m_sampleComponent->setCurrentIndex(kNPred);
    auto* sampleButton = new QPushButton(tr("Sample candidates"), this);
    sampleButton->setObjectName("sampleButton");
    auto* shapesButton = new QPushButton(tr("Show shapes"), this);
    sample->addWidget(new QLabel(tr("Curves of")));
    sample->addWidget(m_sampleCount);
    sample->addWidget(new QLabel(tr("sampled candidates for")));
    sample->addWidget(m_sampleComponent);
    sample->addWidget(sampleButton);
    sample->addWidget(shapesButton);
    sample->addStretch();
    connect(sampleButton, &QPushButton::clicked, this, &SearchSpacePanel::sampleCandidates);
    connect(shapesButton, &QPushButton::clicked, this, &SearchSpacePanel::updateChart);

    return sample;
}

SearchSpacePanel::SearchSpacePanel(QWidget* parent) : QWidget(parent)
{
    QGridLayout* grid = componentGrid();
    QHBoxLayout* extra = shapeOptions();
    QHBoxLayout* sample = samplingRow();
    m_chart = new QChart();
    m_chart->setTitle(tr("pi_i(alpha), each normalised to its range"));
    auto* view = new QChartView(m_chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(280);

    auto* box = new QGroupBox(tr("Bounds and shapes"), this);
    auto* bl = new QVBoxLayout(box);
    bl->addLayout(grid);
    bl->addLayout(extra);
    auto* l = new QVBoxLayout(this);
    l->addWidget(box);
    l->addLayout(sample);
    l->addWidget(view, 1);
    setBounds(DesignBounds{});
}

DesignBounds SearchSpacePanel::bounds() const
{
    DesignBounds b;
    auto lo = [&](int i) { return valueOf(m_min[static_cast<size_t>(i)]); };
    auto hi = [&](int i) { return valueOf(m_max[static_cast<size_t>(i)]); };
    b.kappaMin = static_cast<int>(lo(kKappa));
    b.kappaMax = static_cast<int>(hi(kKappa));
    b.muMin = lo(kMu);
    b.muMax = hi(kMu);
    b.nPredMin = static_cast<int>(lo(kNPred));
    b.nPredMax = static_cast<int>(hi(kNPred));
    b.nCtrMin = static_cast<int>(lo(kNCtr)); // the grid's n_ctr row: its upper end is N_pred(alpha)
    b.rhoFMin = lo(kRhoF);
    b.rhoFMax = hi(kRhoF);
    b.rhoCstrMin = lo(kRhoCstr);
    b.rhoCstrMax = hi(kRhoCstr);
    b.maxIterMin = static_cast<int>(lo(kMaxIter));
    b.maxIterMax = static_cast<int>(hi(kMaxIter));
    b.sigmaMax = m_sigmaMax->value();
    b.logPenalties = m_logPenalties->isChecked();
    return b;
}

void SearchSpacePanel::setBounds(const DesignBounds& b)
{
    m_updating = true;
    setValueOf(m_min[kKappa], b.kappaMin);
    setValueOf(m_max[kKappa], b.kappaMax);
    setValueOf(m_min[kMu], b.muMin);
    setValueOf(m_max[kMu], b.muMax);
    setValueOf(m_min[kNPred], b.nPredMin);
    setValueOf(m_max[kNPred], b.nPredMax);
    setValueOf(m_min[kNCtr], b.nCtrMin);
    setValueOf(m_max[kNCtr], b.nPredMax);
    setValueOf(m_min[kRhoF], b.rhoFMin);
    setValueOf(m_max[kRhoF], b.rhoFMax);
    setValueOf(m_min[kRhoCstr], b.rhoCstrMin);
    setValueOf(m_max[kRhoCstr], b.rhoCstrMax);
    setValueOf(m_min[kMaxIter], b.maxIterMin);
    setValueOf(m_max[kMaxIter], b.maxIterMax);
    m_sigmaMax->setValue(b.sigmaMax);
    m_logPenalties->setChecked(b.logPenalties);
    m_updating = false;
    updateChart();
}

void SearchSpacePanel::resetBounds()
{
    const DesignBounds defaults = recommendedStudyOptions().bounds;
    m_updating = true;
    for (QSpinBox* sg : m_sigma) {
        sg->setValue(1);
        sg->setProperty("last", 1);
    }
    m_updating = false;
    setBounds(defaults);
}

void SearchSpacePanel::checkBounds()
{
    // The core decides what cannot be studied (DesignBounds::issues); this says it in the user's
    // language and marks the boxes of each component at fault.
    m_invalid.clear();
    std::array<QString, kNumComponents> why{};
    for (const BoundsIssue& issue : bounds().issues()) {
        const int c = issue.component;
        QString text;
        switch (issue.kind) {
        case BoundsIssue::Kind::Crossed:
            text = tr("%1: the lower bound %2 is above the upper bound %3")
                       .arg(componentName(c))
                       .arg(valueOf(m_min[static_cast<size_t>(c)]))
                       .arg(valueOf(m_max[static_cast<size_t>(c)]));
            break;
        case BoundsIssue::Kind::LogScaleNeedsPositive:
            text = tr("%1: a log scale needs a positive lower bound").arg(componentName(c));
            break;
        case BoundsIssue::Kind::OutOfRange: text = QString::fromStdString(issue.message); break;
        }
        if (c >= 0 && why[static_cast<size_t>(c)].isEmpty())
            why[static_cast<size_t>(c)] = text;
        if (m_invalid.isEmpty())
            m_invalid = text;
    }
    for (int i = 0; i < kNumComponents; ++i) {
        const QString& reason = why[static_cast<size_t>(i)];
        const QString style = reason.isEmpty() ? QString() : QStringLiteral("background-color: #ffd6d6;");
        // n_ctr's upper box follows N_pred(alpha) and is not the user's: only its lower one is marked.
        for (QAbstractSpinBox* box : {m_min[static_cast<size_t>(i)], m_max[static_cast<size_t>(i)]}) {
            if (i == kNCtr && box == m_max[kNCtr])
                continue;
            box->setStyleSheet(style);
            box->setToolTip(reason);
        }
    }
}

Sigma SearchSpacePanel::shapes() const
{
    Sigma s{};
    for (int i = 0; i < kNumComponents; ++i)
        s[static_cast<size_t>(i)] = m_sigma[static_cast<size_t>(i)]->value();
    return s;
}

namespace {
void plot(QChart* chart, const std::vector<std::pair<QString, std::vector<QPointF>>>& curves)
{
    chart->removeAllSeries();
    for (auto* a : chart->axes()) {
        chart->removeAxis(a);
        delete a; // removeAxis hands the axis back to us
    }
    auto* ax = new QValueAxis();
    ax->setRange(0, 1);
    ax->setTitleText(QObject::tr("alpha"));
    auto* ay = new QValueAxis();
    ay->setRange(0, 1);
    ay->setTitleText(QObject::tr("(pi_i - lower) / (upper - lower)"));
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    int colour = 0; // each curve its own of the 12 (the theme's repeat after 5)
    for (const auto& [name, pts] : curves) {
        auto* s = new QLineSeries();
        s->setName(name);
        s->setColor(seriesColour(colour++));
        s->append(QList<QPointF>(pts.begin(), pts.end()));
        chart->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
}
} // namespace

namespace {
/// pi_i(alpha) for alpha in [0, 1], normalised to [lo, hi]. Where pi_i is not a number (a log
/// scale over a range that includes 0, which checkBounds reports) the curve has no point.
std::vector<QPointF> normalisedCurve(const Sigma& s, const DesignBounds& b, int component, double lo, double hi)
{
    std::vector<QPointF> pts;
    for (int k = 0; k <= 50; ++k) {
        const double a = k / 50.0;
        const double v = componentValue(piOf(s, a, b), component);
        if (std::isfinite(v))
            pts.emplace_back(a, hi > lo ? (v - lo) / (hi - lo) : 0.0);
    }
    return pts;
}
} // namespace

void SearchSpacePanel::updateChart()
{
    if (m_updating)
        return;
    setValueOf(m_max[kNCtr], valueOf(m_max[kNPred]));
    checkBounds();
    const DesignBounds b = bounds();
    const Sigma s = shapes();
    std::vector<std::pair<QString, std::vector<QPointF>>> curves;
    for (int i = 0; i < kNumComponents; ++i) {
        const double lo = i == kNCtr ? b.nCtrMin : valueOf(m_min[static_cast<size_t>(i)]);
        const double hi = valueOf(m_max[static_cast<size_t>(i)]);
        curves.emplace_back(QString("%1 (sigma %2)").arg(componentName(i)).arg(s[static_cast<size_t>(i)]),
                            normalisedCurve(s, b, i, lo, hi));
    }
    plot(m_chart, curves);
    m_chart->setTitle(tr("pi_i(alpha), each normalised to its range"));
    m_chart->legend()->setVisible(true);
    emit boundsChanged();
}

void SearchSpacePanel::sampleCandidates()
{
    const DesignBounds b = bounds();
    const int comp = m_sampleComponent->currentIndex();
    Rng rng(1);
    std::vector<std::pair<QString, std::vector<QPointF>>> curves;
    const double lo = comp == kNCtr ? b.nCtrMin : valueOf(m_min[static_cast<size_t>(comp)]);
    const double hi = valueOf(m_max[static_cast<size_t>(comp)]);
    for (int n = 0; n < m_sampleCount->value(); ++n) {
        const Sigma s = sampleSigma(rng, b.sigmaMax);
        curves.emplace_back(QString("sigma %1").arg(s[static_cast<size_t>(comp)]), normalisedCurve(s, b, comp, lo, hi));
    }
    plot(m_chart, curves);
    m_chart->legend()->setVisible(m_sampleCount->value() <= 12);
    m_chart->setTitle(tr("%1(alpha) for %2 sampled candidates").arg(componentName(comp)).arg(m_sampleCount->value()));
}

} // namespace mpct::gui
