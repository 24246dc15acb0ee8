// suiboku [FILE] — the desktop application (ui/main_window.hpp). FILE is a mesh (extracted at
// once) or a project. --help and --version print and exit without opening a window (nor needing
// a display): the command line is read under a QCoreApplication first.
//
// Closing the window ends the process within 2 s whatever runs: the window cancels its jobs, and
// should one still be inside a stage that checks for Cancel only at its end (an extraction stage
// on a huge mesh), a watchdog ends the process 1 s after the event loop — nothing unsaved lives
// in a worker (the user already chose Save or Discard). For tests and scripted runs,
// SUIBOKU_CLOSE_AT_PROGRESS=N closes the window, as a user would, once the extraction's progress
// reaches N % (and says so on stderr).
#include <QApplication>
#include <QCommandLineParser>
#include <QMainWindow>
#include <QMessageBox>
#include <QProgressBar>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/base/huge_page_allocator.hpp"
#include "ui/main_window.hpp"
#include "ui/translation.hpp"

namespace {

void name_application() {
  QCoreApplication::setApplicationName("suiboku");
  QCoreApplication::setOrganizationName("Suiboku");
  QCoreApplication::setApplicationVersion(SUIBOKU_VERSION);
}

void close_at_progress(QMainWindow& window, int percent) {
  auto* bar = window.findChild<QProgressBar*>("extract_progress");
  if (!bar) return;
  QObject::connect(bar, &QProgressBar::valueChanged, &window, [&window, percent](int value) {
    static bool closing = false;
    if (closing || value < percent) return;
    closing = true;
    std::fprintf(stderr, "suiboku: closing the window at %d %%\n", value);
    QTimer::singleShot(0, &window, [&window] { window.close(); });
  });
}

}  // namespace

int main(int argc, char** argv) {
  suiboku::use_huge_pages_for_large_mats();
  QStringList files;
  {
    QCoreApplication core(argc, argv);
    name_application();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Turns a 3D model into an oriental ink painting drawn by a Dobot Magician.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "A mesh (.ply, .obj, …) or a project (.suiboku).",
                                 "[FILE]");
    parser.process(core);  // --help / --version print and exit here
    files = parser.positionalArguments();
    if (files.size() > 1) {
      std::fprintf(stderr, "suiboku: at most one FILE\n");
      return 2;
    }
  }
  QApplication app(argc, argv);
  name_application();
  const suiboku::ui::Translation translation;  // the user's language, where Suiboku has it
  suiboku::ui::MainWindow window;
  window.show();
  if (const QByteArray at = qgetenv("SUIBOKU_CLOSE_AT_PROGRESS"); !at.isEmpty())
    close_at_progress(window, at.toInt());
  if (!files.isEmpty()) {
    window.open_path(files.front());
  } else if (const QString left = suiboku::ui::MainWindow::pending_recovery(); !left.isEmpty()) {
    if (QMessageBox::question(
            &window, QCoreApplication::translate("main", "Recover"),
            QCoreApplication::translate(
                "main", "Suiboku did not close cleanly. Recover the autosaved painting %1?")
                .arg(left)) == QMessageBox::Yes)
      window.recover(left);
  }
  const int status = QApplication::exec();
  std::thread([status] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    std::fflush(nullptr);
    std::_Exit(status);
  }).detach();
  return status;  // the window's destructor joins its jobs, unless the watchdog ends it first
}
