// SPDX-License-Identifier: GPL-3.0-or-later
// The process main_window_test kills: a window with an unsaved edit. It prints "ready" once
// the recovery copy is on disk, then waits to be killed (SIGKILL: nothing of Furrow runs).
#include "model/machine.h"
#include "widgets/project_document.h"
#include "workbench/main_window.h"
#include "workbench/recovery.h"

#include <QApplication>
#include <QFile>
#include <QStandardPaths>
#include <QTimer>

#include <cstdio>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    // The same names and test locations as main_window_test, so that it finds the copy.
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-main-window-test"));
    furrow::MainWindow window;
    window.openExample();
    furrow::Machine machine = window.document()->machine();
    machine.turningRadius = argc > 1 ? QString::fromLatin1(argv[1]).toDouble() : 2.25;
    window.document()->editMachine(machine, QStringLiteral("Change turning radius"));
    auto *poll = new QTimer(&app);
    QObject::connect(poll, &QTimer::timeout, &app, [&window, poll] {
        if (QFile::exists(window.recovery()->path())) {
            poll->stop();
            std::printf("ready\n");
            std::fflush(stdout);
        }
    });
    poll->start(20);
    return QApplication::exec();
}
