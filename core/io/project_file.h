// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/loaded.h"
#include "model/project.h"

#include <string>
#include <string_view>

namespace furrow {

/// Version of the .furrow format this build writes and the newest it reads.
inline constexpr int kProjectSchemaVersion = 1;

/// The project as .furrow JSON text (C locale, shortest round-trip numbers).
std::string projectToJson(const Project &project);

/// Reads .furrow JSON text. Every problem names `fileName`, the line and column, and the
/// JSON path. A file whose schema_version is newer or unknown is refused.
Loaded<Project> projectFromJson(std::string_view text, const std::string &fileName);

/// Reads a .furrow file from disk.
Loaded<Project> loadProject(const std::string &path);

/// Writes atomically: to a temporary file beside `path`, flushed, then renamed over it, so
/// a failure never leaves a half-written project. Returns the problems (empty on success).
Problems saveProject(const Project &project, const std::string &path);

} // namespace furrow
