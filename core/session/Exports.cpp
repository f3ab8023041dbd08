#include "session/Exports.h"

#include <nlohmann/json.hpp>

namespace mpct {

std::string exportStudyText(const ProjectStore& store, long studyId, ExportFormat format, int candidate)
{
    return exportFromProject(store, studyId, format, candidate);
}

void exportStudy(const ProjectStore& store, long studyId, ExportFormat format, int candidate, const std::string& path)
{
    exportToPath(store, studyId, format, candidate, path);
}

ExportedSetting readExportedSetting(const std::string& text, const std::string& file)
{
    try {
        ExportedSetting e = codec::decode<ExportedSetting>(nlohmann::json::parse(text));
        e.setting.validate();
        return e;
    } catch (const std::exception& ex) {
        throw std::runtime_error(file + ": neither a project file nor an exported setting (" + ex.what() + ")");
    }
}

} // namespace mpct
