// suiboku [FILE] — the desktop application (ui/main_window.hpp). FILE is a mesh (extracted at
// once) or a project. --help and --version print and exit without opening a window (nor needing
// a display): the command line is read under a QCoreApplication first.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <cstdio>

#include "ui/main_window.hpp"

namespace {

void name_application() {
  QCoreApplication::setApplicationName("suiboku");
  QCoreApplication::setOrganizationName("Suiboku");
  QCoreApplication::setApplicationVersion(SUIBOKU_VERSION);
}

}  // namespace

int main(int argc, char** argv) {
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
  suiboku::ui::MainWindow window;
  window.show();
  if (!files.isEmpty()) {
    window.open_path(files.front());
  } else if (const QString left = suiboku::ui::MainWindow::pending_recovery(); !left.isEmpty()) {
    if (QMessageBox::question(&window, "Recover",
                              "Suiboku did not close cleanly. Recover the autosaved painting " +
                                  left + "?") == QMessageBox::Yes)
      window.recover(left);
  }
  return QApplication::exec();
}
