// SPDX-License-Identifier: GPL-3.0-or-later
// Running a program (furrow-cli, pdftotext, xmllint …) from a test and taking what it says.
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace furrow::testing {

struct ProcessRun {
    int exitCode {-1}; ///< -1: it crashed or hung
    QByteArray out;
    QByteArray err;
};

/// Runs `program` to its end. A guard against a hang, not a measurement: a process still
/// running after `timeout` is killed and fails the test through exitCode -1.
inline ProcessRun runProcess(const QString &program, const QStringList &arguments,
                             const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment(),
                             int timeout = 120000 /* [ms] */)
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.setProgram(program);
    process.setArguments(arguments);
    process.start();
    if (!process.waitForFinished(timeout)) {
        process.kill();
        process.waitForFinished();
        return {-1, process.readAllStandardOutput(), process.readAllStandardError()};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1, process.readAllStandardOutput(),
            process.readAllStandardError()};
}

} // namespace furrow::testing
