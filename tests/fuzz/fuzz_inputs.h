// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What each fuzz target does with one input, kept apart from libFuzzer's entry point so that
// the test suite (built with g++, without libFuzzer) replays the seed corpus and every past
// finding through the very same code.

#include <cstddef>
#include <cstdint>
#include <string>

namespace furrow::fuzz {

/// Each returns an empty string when the input was handled as the reader or planner
/// promises, otherwise what went wrong. A crash or sanitizer report is a failure by itself.
std::string checkProjectInput(const std::uint8_t *data, std::size_t size);
std::string checkCsvInput(const std::uint8_t *data, std::size_t size);
std::string checkGeoJsonInput(const std::uint8_t *data, std::size_t size);
/// Decodes a field, a machine, settings and options from the bytes, validates them as the
/// application does, and plans only what is valid.
std::string checkPlannerInput(const std::uint8_t *data, std::size_t size);
/// The field, machine and settings that checkPlannerInput decodes from the bytes, as a .furrow
/// project (JSON), so that a finding opens in furrow-cli and the window (fuzz_decode).
std::string plannerInputAsProject(const std::uint8_t *data, std::size_t size);
/// The bytes as a TASKDATA.XML: its partfields listed, and each (the first few) read.
std::string checkIsoxmlInput(const std::uint8_t *data, std::size_t size);
/// The first byte picks a GIS format (kGisFormats in fuzz_exchange_inputs.cpp), the rest is
/// the file, in GDAL's memory file system: listed, imported without a choice, and each listed
/// polygon (the first few) imported by its layer and position.
std::string checkGisImportInput(const std::uint8_t *data, std::size_t size);

} // namespace furrow::fuzz
