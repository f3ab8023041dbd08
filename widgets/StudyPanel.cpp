#include "StudyPanel.h"
#include "ConditionStyle.h"
#include "Shown.h"
#include "solver/SolverRegistry.h"

#include "design/Certification.h"
#include "session/Devices.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace mpct::gui {

namespace {
QSpinBox* intBox(QWidget* p, const char* name, int lo, int hi)
{
    auto* b = new QSpinBox(p);
    b->setObjectName(name);
    b->setRange(lo, hi);
    return b;
}
QDoubleSpinBox* realBox(QWidget* p, const char* name, double lo, double hi, double step, int decimals)
{
    auto* b = new QDoubleSpinBox(p);
    b->setObjectName(name);
    b->setRange(lo, hi);
    b->setSingleStep(step);
    b->setDecimals(decimals);
    return b;
}
} // namespace

StudyPanel::StudyPanel(bool dialogs, QWidget* parent) : QWidget(parent)
{
    createChoices();
    auto* l = new QHBoxLayout(this);
    l->addWidget(createSettings(createDeviceRow(dialogs)), 1);
    l->addWidget(createCertification(), 1);
    // A choice's longest entry does not set the form's width (the list opens as wide as it needs):
    // both columns fit a 1280-px window, in French too.
    for (QComboBox* c : findChildren<QComboBox*>()) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(18);
    }

    for (QSpinBox* b : {m_trials, m_batches, m_batchSize, m_failures})
        connect(b, qOverload<int>(&QSpinBox::valueChanged), this, &StudyPanel::updateCertification);
    for (QDoubleSpinBox* b : {m_eta, m_delta})
        connect(b, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &StudyPanel::updateCertification);
    connect(m_bound, qOverload<int>(&QComboBox::currentIndexChanged), this, &StudyPanel::updateCertification);
    connect(m_alphaSearch, qOverload<int>(&QComboBox::currentIndexChanged), this, &StudyPanel::updateCertification);
    connect(m_eps, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &StudyPanel::updateCertification);

    m_eta->setValue(0.05);
    m_delta->setValue(1e-3);
    setOptions(recommendedStudyOptions()); // the command line's defaults
    m_device->setCurrentIndex(kThisMachine);
    m_clock->setCurrentIndex(0);
    m_jobs->setValue(std::max(1, std::min(2, QThread::idealThreadCount())));
}

void StudyPanel::createChoices()
{
    m_trials = intBox(this, "trials", 1, 100000);
    m_batches = intBox(this, "batches", 1, 10000);
    m_batchSize = intBox(this, "batchSize", 1, 10000);
    m_gamma = realBox(this, "gamma", 0.01, 1.5, 0.01, 3);
    m_cMax = realBox(this, "cMax", 0, 10, 0.01, 3);
    m_devAcc = realBox(this, "devAcc", 0.0001, 1000, 0.5, 4); // a microcontroller: hundreds of times slower
    m_T = realBox(this, "T", 0.001, 1000, 0.1, 3);
    m_eps = realBox(this, "eps", 0.001, 0.99, 0.01, 3);
    m_seed = intBox(this, "seed", 0, 1000000000);
    m_scenarioSeed = intBox(this, "scenarioSeed", 0, 1000000000);
    m_clock = new QComboBox(this);
    m_clock->setObjectName("clock");
    m_clock->addItem(tr("thread CPU time"), static_cast<int>(ClockKind::Cpu));
    m_clock->addItem(tr("wall time (as in the paper)"), static_cast<int>(ClockKind::Wall));
    m_clock->addItem(tr("deterministic model"), static_cast<int>(ClockKind::Model));
    m_hessian = new QComboBox(this);
    m_hessian->addItem(tr("Gauss-Newton"), static_cast<int>(HessianMode::GaussNewton));
    m_hessian->addItem(tr("exact"), static_cast<int>(HessianMode::Exact));
    m_hessian->addItem(tr("limited-memory (Ipopt)"), static_cast<int>(HessianMode::LimitedMemory));
    m_solver = new QComboBox(this);
    m_solver->setObjectName("solver");
    for (const SolverInfo& s : solvers())
        m_solver->addItem(shown(Phrase(s.label)), static_cast<int>(s.kind));
    m_sampleSolver = new QCheckBox(tr("Draw the solver per candidate (design component)"), this);
    m_sampleSolver->setObjectName("sampleSolver");
    m_signals = new QCheckBox(tr("Meet the document's noise, disturbances and set-point steps"), this);
    m_signals->setObjectName("signals");
    m_signals->setToolTip(tr("What the problem's [scenario.noise], [scenario.d] and [scenario.q_steps] declare, drawn "
                             "per scenario: the controller sees the state with noise and does not know the "
                             "disturbances, and every loop must settle again after each step. Off: the paper's "
                             "loop (the exact state, nominal disturbances, constant set-points). Edit them in the "
                             "problem and run again to see what they change."));
    m_alphaSearch = new QComboBox(this);
    m_alphaSearch->setObjectName("alphaSearch");
    m_alphaSearch->addItem(tr("largest real-time alpha (as in the paper)"), static_cast<int>(AlphaSearch::RealTime));
    m_alphaSearch->addItem(tr("largest admissible alpha"), static_cast<int>(AlphaSearch::Admissible));
    m_alphaSearch->addItem(tr("cost / load front"), static_cast<int>(AlphaSearch::Front));
    m_alphaSearch->setToolTip(
        tr("What phase 1 looks for on A0. On a fast device the paper's search stops every candidate at "
           "alpha = 1, the same setting for all; the admissible search backs off to a cheaper alpha "
           "that also keeps the constraints and the contraction."));
    m_workOrder = new QComboBox(this);
    m_workOrder->setObjectName("workOrder");
    m_workOrder->addItem(tr("batch by batch (as in the paper)"), static_cast<int>(WorkOrder::Batches));
    m_workOrder->addItem(tr("learned: likely failures first"), static_cast<int>(WorkOrder::Learned));
    m_workOrder->setToolTip(
        tr("How phase 2 orders its work. The learned order runs the survivors in waves of %1, those a "
           "classifier of the verdicts so far finds likeliest to fail first, and each wave runs first the "
           "batches that excluded the most settings before it. The certified settings are the same; the "
           "settings that fail cost fewer closed loops.")
            .arg(kLearnedWave));
    m_horizon = new QComboBox(this);
    m_horizon->setObjectName("horizon");
    m_horizon->addItem(tr("until it settles (long run)"), static_cast<int>(Horizon::LongRun));
    m_horizon->addItem(tr("one window T (as in the paper)"), static_cast<int>(Horizon::Window));
    m_horizon->setToolTip(
        tr("How long each closed loop runs and what it must show. Long run: until it settles as the problem's "
           "[settle] section says (by its T_max), its open-loop cost contracting by gamma over every window T "
           "until then; the cost ranks the whole loop. The paper's: one window T, J_ol(m) <= gamma J_ol(1), the "
           "cost over [0, T]; a setting that passes may diverge later."));
    m_delay = new QComboBox(this);
    m_delay->setObjectName("delay");
    m_delay->addItem(tr("at the next update, from the predicted state (real time)"), static_cast<int>(Delay::Update));
    m_delay->addItem(tr("at the next update, from the measured state"), static_cast<int>(Delay::UpdateUncompensated));
    m_delay->addItem(tr("at once (as in the paper)"), static_cast<int>(Delay::None));
    m_delay->setToolTip(
        tr("When a solve's control reaches the plant. A real-time controller computes during the updating period "
           "and applies its result at the next instant, holding the control it committed meanwhile; it then "
           "optimises from the state it predicts there. The paper's loop applies it at once, as if the solve took "
           "no time: a setting certified so may diverge on the target."));
}

QLayout* StudyPanel::createDeviceRow(bool dialogs)
{
    m_device = new QComboBox(this);
    m_device->setObjectName("device");
    m_device->addItem(tr("this machine, its profile (calibrated once, then cached)"));
    m_device->addItem(tr("this machine, timed by the clock"));
    m_device->setToolTip(tr("A device profile (mpctuner calibrate) models the solve times of a device: the "
                            "verdicts are then the same on every machine and under any load, and dev_acc is "
                            "relative to that device. By default this machine's own profile, measured once "
                            "per problem and solver, as the command line does."));
    auto* calibrate = new QPushButton(tr("Calibrate this machine"), this);
    calibrate->setObjectName("calibrateDevice");
    calibrate->setToolTip(tr("Measure this machine running this problem's solver path (a job with progress; "
                             "the profile is cached and selected)"));
    connect(calibrate, &QPushButton::clicked, this, &StudyPanel::calibrateRequested);
    auto* loadDevice = new QPushButton(tr("Load profile..."), this);
    loadDevice->setObjectName("loadDevice");
    connect(loadDevice, &QPushButton::clicked, this, [this, dialogs] {
        if (!dialogs)
            return;
        const QString path = QFileDialog::getOpenFileName(this, tr("Device profile"), QString(),
                                                          tr("Device profiles (*.toml);;All files (*)"));
        if (path.isEmpty())
            return;
        const QString error = loadDeviceProfile(path);
        if (!error.isEmpty())
            QMessageBox::warning(this, tr("Device profile"), error);
    });
    connect(m_device, qOverload<int>(&QComboBox::currentIndexChanged), this, &StudyPanel::deviceChanged);
    deviceChanged();
    // The choice above its two buttons: side by side they set the form's width.
    auto* buttons = new QHBoxLayout();
    buttons->addWidget(calibrate);
    buttons->addWidget(loadDevice);
    buttons->addStretch(1);
    auto* deviceRow = new QVBoxLayout();
    deviceRow->addWidget(m_device);
    deviceRow->addLayout(buttons);
    return deviceRow;
}

QGroupBox* StudyPanel::createSettings(QLayout* deviceRow)
{
    m_jobs = intBox(this, "jobs", 1, 64);
    m_jobs->setToolTip(
        tr("Worker processes for Ipopt (it cannot run in two threads of one process), threads for the fast solver"));

    // Presets: the defaults (as on the command line) or the paper's configuration, one click away.
    auto* recommended = new QPushButton(tr("Recommended"), this);
    recommended->setObjectName("presetRecommended");
    recommended->setToolTip(tr("The fast solver, the cost / load front and the long run: on PVTOL about a minute for "
                               "the paper-scale study, with a choice of certified settings (the command line's "
                               "defaults)"));
    auto* paper = new QPushButton(tr("Paper (Sec. V)"), this);
    paper->setObjectName("presetPaper");
    paper->setToolTip(tr("Ipopt and the largest real-time-feasible alpha, as in the paper"));
    connect(recommended, &QPushButton::clicked, this, [this] { applyPreset(recommendedStudyOptions()); });
    connect(paper, &QPushButton::clicked, this, [this] { applyPreset(paperStudyOptions()); });
    auto* presets = new QHBoxLayout();
    presets->addWidget(recommended);
    presets->addWidget(paper);
    presets->addStretch();

    auto* form = new QFormLayout();
    form->addRow(tr("Preset"), presets);
    form->addRow(tr("Candidates N_trials"), m_trials);
    form->addRow(tr("Scenario batches nb"), m_batches);
    form->addRow(tr("Scenarios per batch nsb"), m_batchSize);
    form->addRow(tr("Contraction gamma"), m_gamma);
    form->addRow(tr("Allowed violation c_max"), m_cMax);
    form->addRow(tr("Target speed-up dev_acc"), m_devAcc);
    form->addRow(tr("Closed loops run"), m_horizon);
    form->addRow(tr("Control applied"), m_delay);
    form->addRow(QString(), m_signals);
    form->addRow(tr("Contraction window T (the document's time unit)"), m_T);
    form->addRow(tr("Alpha precision eps"), m_eps);
    form->addRow(tr("Phase 1 looks for"), m_alphaSearch);
    form->addRow(tr("Phase 2 order"), m_workOrder);
    form->addRow(tr("Candidate seed"), m_seed);
    form->addRow(tr("Scenario seed"), m_scenarioSeed);
    form->addRow(tr("Target device"), deviceRow);
    form->addRow(tr("Clock"), m_clock);
    form->addRow(tr("Solver"), m_solver);
    form->addRow(QString(), m_sampleSolver);
    form->addRow(tr("Hessian"), m_hessian);
    form->addRow(tr("Jobs"), m_jobs);
    auto* settings = new QGroupBox(tr("Study settings"), this);
    settings->setLayout(form);

    return settings;
}

QGroupBox* StudyPanel::createCertification()
{
    m_eta = realBox(this, "eta", 1e-5, 0.99, 0.01, 4);
    m_delta = realBox(this, "delta", 1e-9, 0.5, 1e-3, 6);
    m_failures = intBox(this, "failures", 0, 100);
    m_bound = new QComboBox(this);
    m_bound->addItem(tr("conservative (unrounded K)"), static_cast<int>(CertificationBound::Conservative));
    m_bound->addItem(tr("paper's Table I"), static_cast<int>(CertificationBound::Paper));
    m_bound->addItem(tr("exact binomial"), static_cast<int>(CertificationBound::Exact));
    m_needed = new QLabel(this);
    m_needed->setObjectName("scenariosNeeded");
    m_certificate = new QLabel(this);
    m_certificate->setObjectName("certificate");
    m_certificate->setWordWrap(true);
    auto* size = new QPushButton(tr("Size the batches from (eta, delta)"), this);
    auto* cform = new QFormLayout();
    cform->addRow(tr("Failure probability eta"), m_eta);
    cform->addRow(tr("Confidence parameter delta"), m_delta);
    cform->addRow(tr("Admitted failures r"), m_failures);
    cform->addRow(tr("Bound"), m_bound);
    cform->addRow(tr("Scenarios needed"), m_needed);
    cform->addRow(size);
    cform->addRow(tr("Current sizes give"), m_certificate);
    auto* cert = new QGroupBox(tr("Certification (paper Table I)"), this);
    cert->setLayout(cform);
    connect(size, &QPushButton::clicked, this, &StudyPanel::sizeFromCertificate);
    return cert;
}

StudyOptions StudyPanel::options() const
{
    StudyOptions o;
    o.nTrials = m_trials->value();
    o.nBatches = m_batches->value();
    o.batchSize = m_batchSize->value();
    o.eps = m_eps->value();
    o.seed = static_cast<std::uint64_t>(m_seed->value());
    o.scenarioSeed = static_cast<std::uint64_t>(m_scenarioSeed->value());
    o.eval.sim.gamma = m_gamma->value();
    o.eval.sim.cMax = m_cMax->value();
    o.eval.sim.devAcc = m_devAcc->value();
    o.eval.sim.T = m_T->value();
    o.eval.sim.horizon = static_cast<Horizon>(m_horizon->currentData().toInt());
    o.eval.sim.delay = static_cast<Delay>(m_delay->currentData().toInt());
    o.eval.clock = static_cast<ClockKind>(m_clock->currentData().toInt());
    if (const int d = m_device->currentIndex(); d >= kFirstProfile) {
        o.eval.devices = {m_profiles[static_cast<size_t>(d - kFirstProfile)]};
        o.eval.clock = ClockKind::Model;
    }
    o.eval.solver.hessian = static_cast<HessianMode>(m_hessian->currentData().toInt());
    o.eval.solverKind = static_cast<SolverKind>(m_solver->currentData().toInt());
    o.sampleSolver = m_sampleSolver->isChecked();
    o.eval.sim.scenarioSignals = m_signals->isChecked();
    o.alphaSearch = static_cast<AlphaSearch>(m_alphaSearch->currentData().toInt());
    o.workOrder = static_cast<WorkOrder>(m_workOrder->currentData().toInt());
    o.delta = m_delta->value();
    o.certification = static_cast<CertificationBound>(m_bound->currentData().toInt());
    return o;
}

void StudyPanel::setOptions(const StudyOptions& o)
{
    m_trials->setValue(o.nTrials);
    m_batches->setValue(o.nBatches);
    m_batchSize->setValue(o.batchSize);
    m_eps->setValue(o.eps);
    m_seed->setValue(static_cast<int>(o.seed));
    m_scenarioSeed->setValue(static_cast<int>(o.scenarioSeed));
    m_gamma->setValue(o.eval.sim.gamma);
    m_cMax->setValue(o.eval.sim.cMax);
    m_devAcc->setValue(o.eval.sim.devAcc);
    m_T->setValue(o.eval.sim.T);
    m_horizon->setCurrentIndex(std::max(0, m_horizon->findData(static_cast<int>(o.eval.sim.horizon))));
    m_delay->setCurrentIndex(std::max(0, m_delay->findData(static_cast<int>(o.eval.sim.delay))));
    m_clock->setCurrentIndex(std::max(0, m_clock->findData(static_cast<int>(o.eval.clock))));
    // A reopened study shows the profile it was run with (the one of its solver).
    const DeviceProfile* d = o.eval.deviceFor(o.eval.solverKind);
    m_device->setCurrentIndex(d ? addProfile(*d) : kClock);
    m_hessian->setCurrentIndex(std::max(0, m_hessian->findData(static_cast<int>(o.eval.solver.hessian))));
    m_solver->setCurrentIndex(std::max(0, m_solver->findData(static_cast<int>(o.eval.solverKind))));
    m_sampleSolver->setChecked(o.sampleSolver);
    m_signals->setChecked(o.eval.sim.scenarioSignals);
    m_alphaSearch->setCurrentIndex(std::max(0, m_alphaSearch->findData(static_cast<int>(o.alphaSearch))));
    m_workOrder->setCurrentIndex(std::max(0, m_workOrder->findData(static_cast<int>(o.workOrder))));
    m_delta->setValue(o.delta);
    m_bound->setCurrentIndex(std::max(0, m_bound->findData(static_cast<int>(o.certification))));
    updateCertification();
}

int StudyPanel::jobs() const { return m_jobs->value(); }

int StudyPanel::addProfile(const DeviceProfile& d)
{
    for (size_t i = 0; i < m_profiles.size(); ++i)
        if (m_profiles[i] == d)
            return static_cast<int>(i) + kFirstProfile;
    m_profiles.push_back(d);
    m_device->addItem(tr("%1 (%2 solver, margin %3)")
                          .arg(shown(d.name), solverName(d.solver))
                          .arg(QLocale().toString(d.margin, 'f', 2)));
    m_device->setItemData(m_device->count() - 1, shown(d.summary()), Qt::ToolTipRole);
    return m_device->count() - 1;
}

QString StudyPanel::loadDeviceProfile(const QString& path)
{
    try {
        // The profile is one solver's: that solver is selected with it, so that the study uses it.
        selectProfile(readDeviceProfile(path.toStdString()));
        return {};
    } catch (const std::exception& e) {
        return shown(e.what());
    }
}

void StudyPanel::setDefaultWindow(double T)
{
    // A window the user typed stays; the previous problem's default follows the problem.
    if (m_defaultWindow == 0.0 || std::abs(m_T->value() - m_defaultWindow) < 1e-9 * m_defaultWindow)
        m_T->setValue(T);
    m_defaultWindow = T;
}

void StudyPanel::applyPreset(const StudyOptions& preset)
{
    const int device = m_device->currentIndex(); // the target stays the user's choice
    StudyOptions o = preset;
    if (m_defaultWindow > 0) // the presets' window is the problem's, in its own time scale
        o.eval.sim.T = m_defaultWindow;
    setOptions(o);
    m_device->setCurrentIndex(device);
    emit presetApplied(o);
}

bool StudyPanel::usesThisMachineProfile() const { return m_device->currentIndex() == kThisMachine; }

void StudyPanel::selectProfile(const DeviceProfile& d)
{
    m_device->setCurrentIndex(addProfile(d));
    m_solver->setCurrentIndex(std::max(0, m_solver->findData(static_cast<int>(d.solver))));
}

void StudyPanel::deviceChanged()
{
    const bool profiled = m_device->currentIndex() != kClock;
    m_clock->setEnabled(!profiled);
    m_clock->setToolTip(profiled ? tr("With a device profile, solve times are modelled for that device") : QString());
}

int StudyPanel::mostCertifiedTrials() const
{
    // The front certifies several settings per sigma: its certificate counts every setting that
    // enters phase 2 (known after phase 1), at most what StudyOptions::maxCandidates says.
    return static_cast<int>(std::min<long long>(options().maxCandidates(), 1000000000));
}

void StudyPanel::updateCertification()
{
    const auto b = static_cast<CertificationBound>(m_bound->currentData().toInt());
    try {
        const int most = mostCertifiedTrials();
        const long need = scenariosNeeded(most, m_eta->value(), m_delta->value(), m_failures->value(), b);
        m_needed->setText(tr("%1 scenarios").arg(need));
        const long have = static_cast<long>(m_batches->value()) * m_batchSize->value();
        const double eta = certifiedEta(have, m_trials->value(), m_delta->value(), 0, b);
        QString text = tr("%1 x %2 = %3 scenarios: with confidence %4, failure probability <= %5 (no failure admitted)")
                           .arg(m_batches->value())
                           .arg(m_batchSize->value())
                           .arg(have)
                           .arg(QLocale().toString(1 - m_delta->value()))
                           .arg(QLocale().toString(eta, 'g', 4));
        double worst = eta;
        if (most > m_trials->value()) {
            worst = certifiedEta(have, most, m_delta->value(), 0, b);
            text += tr("; the front search counts every setting that enters phase 2 (known after phase 1, up to "
                       "%1): with %1, <= %2")
                        .arg(most)
                        .arg(QLocale().toString(worst, 'g', 4));
        }
        if (worst > m_eta->value())
            text += tr(". Short of eta = %1: %2 scenarios are needed (Size the batches from (eta, delta))")
                        .arg(QLocale().toString(m_eta->value()))
                        .arg(need);
        m_certificate->setText(text);
    } catch (const std::exception& e) {
        m_needed->setText(shown(e.what()));
    }
}

void StudyPanel::sizeFromCertificate()
{
    const auto b = static_cast<CertificationBound>(m_bound->currentData().toInt());
    const long n = scenariosNeeded(mostCertifiedTrials(), m_eta->value(), m_delta->value(), m_failures->value(), b);
    m_batches->setValue(static_cast<int>((n + m_batchSize->value() - 1) / m_batchSize->value()));
}

} // namespace mpct::gui
