// The workbench's event-loop latency while a study runs: the gaps between the ticks of a 10 ms
// timer on the window's thread, from Run to the study's end (p50, p99, max), as a user feels
// them. Run it alone and beside busy processes (bench/gui_latency.sh does both):
//   QT_QPA_PLATFORM=offscreen mpct_gui_latency [--trials N] [--jobs J] [--horizon window|long]
#include "JobRunner.h"
#include "MainWindow.h"
#include "StudyPanel.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace mpct;
using namespace mpct::gui;

int main(int argc, char** argv)
{
    int trials = 30, jobs = 2;
    Horizon horizon = Horizon::LongRun;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--trials"))
            trials = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--jobs"))
            jobs = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--horizon"))
            horizon = std::string(argv[i + 1]) == "window" ? Horizon::Window : Horizon::LongRun;
    }
    QApplication app(argc, argv);
    QTemporaryDir dir;
    MainWindow w(WorkbenchOptions{false});
    w.show();
    if (!w.saveProjectAs(dir.filePath("latency.mpcproj")))
        return 1;
    StudyPanel* panel = w.studyPanel();
    panel->findChild<QSpinBox*>("trials")->setValue(trials);
    panel->findChild<QSpinBox*>("jobs")->setValue(jobs);
    panel->findChild<QComboBox*>("device")->setCurrentIndex(1); // this machine, timed by the clock
    auto* h = panel->findChild<QComboBox*>("horizon");
    h->setCurrentIndex(h->findData(static_cast<int>(horizon)));

    std::vector<double> gaps;
    QElapsedTimer since;
    QTimer beat;
    QObject::connect(&beat, &QTimer::timeout, [&] {
        if (w.runner()->isRunning() && since.isValid())
            gaps.push_back(since.nsecsElapsed() / 1e6);
        since.restart();
    });
    beat.start(10);
    QElapsedTimer wall;
    wall.start();
    QObject::connect(&w, &MainWindow::studyFinished, &app, &QApplication::quit);
    QTimer::singleShot(0, &w, [&] {
        w.runAction()->trigger();
        if (!w.runner()->isRunning()) {
            std::fprintf(stderr, "the study did not start: %s\n", qPrintable(w.runAction()->toolTip()));
            app.exit(1);
        }
    });
    if (app.exec() != 0 || gaps.empty())
        return 1;
    std::sort(gaps.begin(), gaps.end());
    auto pct = [&](double p) { return gaps[std::min(gaps.size() - 1, static_cast<size_t>(p * gaps.size()))]; };
    std::printf("study %.1f s wall, %zu ticks of a 10 ms timer: gap p50 %.1f ms, p99 %.1f ms, max %.1f ms\n",
                wall.elapsed() / 1000.0, gaps.size(), pct(0.5), pct(0.99), gaps.back());
    return 0;
}
