#pragma once
/// \file Exports.h
/// What a study certified, written out, as both clients export it: a setting as JSON or as a C
/// header, the admissible table or the per-scenario indicators as CSV, the certified controller
/// as a C99 directory (core/export). And an exported setting read back (simulate --from).

#include "codec/Codec.h"
#include "export/Export.h"

#include <string>

namespace mpct {

/// The export of study `studyId` of `store` as text (`candidate` < 0: the admissible setting of
/// lowest cost). Throws StoreError naming what is missing; Controller is a directory (exportStudy).
std::string exportStudyText(const ProjectStore& store, long studyId, ExportFormat format, int candidate = -1);
/// The export written to `path`: a file whole or not at all, or for Controller a directory.
void exportStudy(const ProjectStore& store, long studyId, ExportFormat format, int candidate, const std::string& path);

/// The setting of `export --format json`'s text; throws std::runtime_error naming `file`.
ExportedSetting readExportedSetting(const std::string& text, const std::string& file);

} // namespace mpct
