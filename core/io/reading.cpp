// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/reading.h"

namespace furrow {

void ProblemList::add(Problem problem)
{
    if (full_)
        return;
    if (problems_.size() == kMaximumProblemsPerFile) {
        Problem stop {ProblemCode::TooManyProblems};
        stop.file = file_;
        stop.values = {double(kMaximumProblemsPerFile)};
        problems_.push_back(std::move(stop));
        full_ = true;
        return;
    }
    if (problem.file.empty())
        problem.file = file_;
    problems_.push_back(std::move(problem));
}

void ProblemList::add(const Problems &problems)
{
    for (const Problem &p : problems)
        add(p);
}

std::size_t ProblemList::errorCount() const
{
    std::size_t count = 0;
    for (const Problem &p : problems_)
        count += p.isError() ? 1 : 0;
    return count;
}

Problem problemAt(ProblemCode code, const json::Value &value, const std::string &path)
{
    Problem p {code};
    p.line = value.position().line;
    p.column = value.position().column;
    p.jsonPath = path;
    return p;
}

bool isBlank(std::string_view text)
{
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    for (const char c : text)
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v')
            return false;
    return true;
}

} // namespace furrow
