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
class QLabel;
class QSpinBox;

namespace mpct::gui {

class StudyPanel : public QWidget {
    Q_OBJECT
public:
    explicit StudyPanel(QWidget* parent = nullptr);

    /// The options on screen (bounds come from the search-space panel).
    StudyOptions options() const;
    void setOptions(const StudyOptions& o);
    int jobs() const;
    QLabel* certificateLabel() const { return m_certificate; }
    /// Reads a device profile (mpctuner calibrate) and selects it: the study's solve times are
    /// then modelled for that device. Returns the error (file:line:column: field) or empty.
    QString loadDeviceProfile(const QString& path);

public slots:
    void updateCertification();
    /// Sets nb so that nb * nsb reaches what (eta, delta) need.
    void sizeFromCertificate();

private:
    QSpinBox *m_trials, *m_batches, *m_batchSize, *m_seed, *m_scenarioSeed, *m_jobs, *m_failures;
    QDoubleSpinBox *m_gamma, *m_cMax, *m_devAcc, *m_T, *m_eps, *m_eta, *m_delta;
    QComboBox *m_clock, *m_hessian, *m_solver, *m_bound, *m_alphaSearch;
    QLabel *m_needed, *m_certificate;
    QCheckBox* m_sampleSolver;
    QComboBox* m_device;                   ///< "this machine" (index 0), then the loaded profiles
    std::vector<DeviceProfile> m_profiles; ///< m_profiles[i] is item i + 1 of m_device
    int addProfile(const DeviceProfile& d);
    void deviceChanged();
};

} // namespace mpct::gui
