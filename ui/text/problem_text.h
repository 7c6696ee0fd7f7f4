// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <QCoreApplication>
#include <QString>

namespace furrow {

/// Words core's problems for people. Lives in furrow_text (Qt Core only) so that both the
/// command line and the desktop application use the same, translated, wording.
class ProblemText {
    Q_DECLARE_TR_FUNCTIONS(ProblemText)

public:
    /// "implement width" for "implement_width_m".
    static QString parameterLabel(const std::string &subject);
    /// What is wrong, in a sentence.
    static QString message(const Problem &problem);
    /// "field.csv:3:7" or "project.furrow at /machine/turning_radius_m"; empty if unknown.
    static QString location(const Problem &problem);
    /// "LOCATION: error: MESSAGE", as the command line prints it.
    static QString line(const Problem &problem);
    /// "U turn" for "u": a turn named as in files, as people call it.
    static QString turnName(const std::string &key);
};

} // namespace furrow
