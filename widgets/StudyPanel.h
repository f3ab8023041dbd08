#pragma once
/// \file StudyPanel.h
/// Study settings (N_trials, nb, nsb, gamma, c_max, dev_acc, T, eps, seeds, clock, Hessian,
/// jobs) with the certification calculator beside nb * nsb: the scenarios (eta, delta) need,
/// and the certificate the current sizes give.

#include "design/Study.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLayout;
class QSpinBox;

namespace mpct::gui {

class StudyPanel : public QWidget {
    Q_OBJECT
public:
    /// `dialogs` false: Load profile opens no file dialog (WorkbenchOptions::dialogs).
    explicit StudyPanel(bool dialogs = true, QWidget* parent = nullptr);

    /// The options on screen (bounds come from the search-space panel).
    StudyOptions options() const;
    void setOptions(const StudyOptions& o);
    int jobs() const;
    /// Reads a device profile (mpctuner calibrate) and selects it: the study's solve times are
    /// then modelled for that device. Returns the error (file:line:column: field) or empty.
    QString loadDeviceProfile(const QString& path);
    /// True when the target is this machine through its profile (the default, as on the command
    /// line): the window resolves it at Run, calibrating once if there is none yet.
    bool usesThisMachineProfile() const;
    /// Adds `d` to the devices (once) and selects it.
    void selectProfile(const DeviceProfile& d);
    /// The problem's default window T (defaultWindow): shown unless the user set another, and what
    /// the presets use.
    void setDefaultWindow(double T);

signals:
    /// "Calibrate this machine" was pressed.
    void calibrateRequested();
    /// A preset button set these options (their bounds belong to the search space).
    void presetApplied(const mpct::StudyOptions& options);

public slots:
    void updateCertification();
    /// The most settings the certificate may count: N_trials, or with the front search one per
    /// point of its grid per sigma (the count is known after phase 1).
    int mostCertifiedTrials() const;
    /// Sets nb so that nb * nsb reaches what (eta, delta) need.
    void sizeFromCertificate();

private:
    /// The boxes and choices of the study settings.
    void createChoices();
    /// The device choice with Calibrate and Load profile (`dialogs`: WorkbenchOptions::dialogs).
    QLayout* createDeviceRow(bool dialogs);
    /// The presets and the settings form.
    QGroupBox* createSettings(QLayout* deviceRow);
    /// The certification group: eta, delta, r, the bound and what the sizes give.
    QGroupBox* createCertification();

    QSpinBox *m_trials, *m_batches, *m_batchSize, *m_seed, *m_scenarioSeed, *m_jobs, *m_failures;
    QDoubleSpinBox *m_gamma, *m_cMax, *m_devAcc, *m_T, *m_eps, *m_eta, *m_delta;
    QComboBox *m_clock, *m_hessian, *m_solver, *m_bound, *m_alphaSearch, *m_workOrder, *m_horizon, *m_delay;
    QLabel *m_needed, *m_certificate;
    QCheckBox *m_sampleSolver, *m_signals;
    /// kThisMachine, kClock, then the loaded profiles: m_profiles[i] is item kFirstProfile + i
    QComboBox* m_device;
    std::vector<DeviceProfile> m_profiles;
    static constexpr int kThisMachine = 0, kClock = 1, kFirstProfile = 2;
    int addProfile(const DeviceProfile& d);
    /// The preset's options, the target device kept.
    void applyPreset(const StudyOptions& o);
    void deviceChanged();
    double m_defaultWindow = 0.0; ///< the problem's T (0: none yet)
};

} // namespace mpct::gui
