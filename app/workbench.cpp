// mpctuner-workbench: the desktop application. Options:
//   --project P.mpcproj   open a project      --problem F.toml   load a problem document
//   --tab N               show flow tab N (0 problem, 1 search space, 2 study, 3 results)
//   --results-tab N       show results sub-tab N (0 exclusions, 1 candidates, 2 trade-off, 3 trajectories,
//                         4 parallel coordinates, 5 importance, 6 studies)
//   --compare A,B         compare studies A and B of the project (on the studies tab)
//   --screenshot F.png    render the window, save it, exit (works under QT_QPA_PLATFORM=offscreen)
//   --size WxH            the window's size (default 1400x900)
#include "Environment.h"
#include "Language.h"
#include "MainWindow.h"
#include "ResultsPanel.h"
#include "StudiesPanel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QLocale>
#include <QSettings>
#include <QSize>
#include <QTabWidget>
#include <QTimer>

#include <cstring>

namespace {

struct Options {
    QCommandLineOption project{"project", QCoreApplication::translate("QApplication", "Open this project file."),
                               "file"};
    QCommandLineOption problem{"problem", QCoreApplication::translate("QApplication", "Load this problem document."),
                               "file"};
    QCommandLineOption tab{"tab", QCoreApplication::translate("QApplication", "Show this flow tab (0-3)."), "n"};
    QCommandLineOption resultsTab{"results-tab",
                                  QCoreApplication::translate("QApplication", "Show this results tab (0-6)."), "n"};
    QCommandLineOption compare{
        "compare", QCoreApplication::translate("QApplication", "Compare these two studies of the project."), "a,b"};
    QCommandLineOption shot{
        "screenshot", QCoreApplication::translate("QApplication", "Save a screenshot of the window and exit."), "file"};
    QCommandLineOption size{
        "size", QCoreApplication::translate("QApplication", "The window's size (default 1400x900)."), "WxH"};

    void addTo(QCommandLineParser& p) const
    {
        p.setApplicationDescription(QCoreApplication::translate("QApplication", "Real-time NMPC tuning workbench"));
        p.addHelpOption();
        p.addVersionOption();
        p.addOptions({project, problem, tab, resultsTab, compare, shot, size});
    }
};

void nameApplication()
{
    QCoreApplication::setOrganizationName("MPC Tuner");
    QCoreApplication::setApplicationName("MPC Tuner Workbench");
    QCoreApplication::setApplicationVersion("0.1.0");
}

/// --help and --version answer without a window system: a QApplication aborts where there is
/// no display, and these need none.
bool asksOnlyForText(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char* o : {"-h", "--help", "--help-all", "-?", "-v", "--version"})
            if (std::strcmp(argv[i], o) == 0)
                return true;
    return false;
}

} // namespace

int main(int argc, char** argv)
{
    if (asksOnlyForText(argc, argv)) {
        QCoreApplication text(argc, argv);
        nameApplication();
        QCommandLineParser p;
        Options().addTo(p);
        p.process(text); // prints and exits
        return 0;
    }
    QApplication app(argc, argv);
    nameApplication();

    // Language: the menu's choice if any, else the system locale.
    const QString chosen = QSettings().value("language").toString();
    const QLocale locale = chosen.isEmpty() ? QLocale::system() : QLocale(chosen);
    QLocale::setDefault(locale); // numbers in the boxes, the charts, the table and the certificate follow the language
    const auto translations = mpct::gui::installTranslations(locale);

    QCommandLineParser p;
    const Options o;
    o.addTo(p);
    p.process(app);
    const auto& [project, problem, tab, resultsTab, compare, shot, size] = o;

    mpct::gui::WorkbenchOptions options;
    options.dialogs = !mpct::app::noDialogsFromEnvironment();
    options.backend = mpct::app::ocpBackendFromEnvironment();
    mpct::gui::MainWindow w(options);
    QSize windowSize(1400, 900);
    if (p.isSet(size)) {
        const QStringList wh = p.value(size).split('x');
        bool okW = false, okH = false;
        if (wh.size() == 2)
            windowSize = QSize(wh[0].toInt(&okW), wh[1].toInt(&okH));
        if (!okW || !okH || windowSize.width() < 200 || windowSize.height() < 200 || windowSize.width() > 10000 ||
            windowSize.height() > 10000) {
            qCritical("--size %s: the window's width and height in pixels, as 1280x800", qPrintable(p.value(size)));
            return 2;
        }
    }
    w.resize(windowSize);
    if (p.isSet(project) && !w.openProject(p.value(project)))
        return 1;
    if (p.isSet(problem))
        if (const QString why = w.loadProblemFile(p.value(problem)); !why.isEmpty()) {
            qCritical("%s", qPrintable(why));
            return 1;
        }
    if (p.isSet(tab))
        w.flow()->setCurrentIndex(p.value(tab).toInt());
    if (p.isSet(resultsTab))
        w.results()->tabs()->setCurrentIndex(p.value(resultsTab).toInt());
    if (p.isSet(compare)) {
        const QStringList ids = p.value(compare).split(',');
        if (ids.size() != 2 || !w.studies()->compare(ids[0].toLong(), ids[1].toLong())) {
            qCritical("--compare %s: two studies of the project, as A,B", qPrintable(p.value(compare)));
            return 1;
        }
    }
    w.show();
    if (p.isSet(shot)) {
        const QString file = p.value(shot);
        QTimer::singleShot(300, &w, [&w, file] {
            const bool ok = w.grab().save(file);
            QApplication::exit(ok ? 0 : 1);
        });
    }
    return app.exec();
}
