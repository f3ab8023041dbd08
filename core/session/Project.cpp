#include "session/Project.h"

#include "session/StudySession.h"

#include <filesystem>
#include <system_error>

namespace mpct {

namespace fs = std::filesystem;

std::unique_ptr<Project> Project::open(const std::string& path)
{
    std::unique_ptr<ProjectStore> store;
    std::string readOnly;
    try {
        store = ProjectStore::open(path, ProjectStore::Mode::ReadWrite);
    } catch (const StoreError& e) {
        // Still readable? Then it is shown read-only rather than not at all.
        store = ProjectStore::open(path, ProjectStore::Mode::ReadOnly); // throws what makes it unreadable
        readOnly = e.what();
    }
    std::unique_ptr<Project> p(new Project(std::move(store)));
    p->m_readOnlyReason = readOnly;
    (void)p->m_store->problems(); // every stored problem readable
    const auto studies = p->m_store->studies();
    if (!studies.empty())
        p->m_latest = loadStudyAsItStands(*p->m_store, studies.back().id);
    return p;
}

std::unique_ptr<Project> Project::create(const std::string& path)
{
    return std::unique_ptr<Project>(new Project(ProjectStore::open(path, ProjectStore::Mode::Create)));
}

bool Project::holdsStudies(const std::string& path)
{
    try {
        return !ProjectStore::open(path, ProjectStore::Mode::ReadOnly)->studies().empty();
    } catch (const std::exception&) {
        return false;
    }
}

void Project::saveAs(const std::string& path, const std::string& untitledDir)
{
    const std::string old = m_store->path();
    if (fs::weakly_canonical(old) == fs::weakly_canonical(path))
        return;
    // Closed first: closing checkpoints the journal into the file, so the file is the whole project.
    m_store.reset();
    const std::string part = path + ".part";
    std::error_code ec;
    fs::copy_file(old, part, fs::copy_options::overwrite_existing, ec);
    if (!ec)
        fs::rename(part, path, ec); // whole or not at all
    if (ec) {
        fs::remove(part);
        m_store = ProjectStore::open(old, ProjectStore::Mode::ReadWrite); // the project stays where it was
        throw StoreError(path + ": cannot write the copy (" + ec.message() + ")");
    }
    m_store = ProjectStore::open(path, ProjectStore::Mode::ReadWrite);
    m_readOnlyReason.clear();
    // An untitled project saved under a name is that name now: not offered again later.
    const fs::path was(old);
    if (!untitledDir.empty() && was.filename().string().rfind("untitled-", 0) == 0 &&
        fs::weakly_canonical(was.parent_path()) == fs::weakly_canonical(untitledDir))
        for (const char* ext : {"", "-wal", "-shm"})
            fs::remove(old + ext, ec);
}

void Project::saveProblem(const std::string& text, const std::string& file, const std::string& name)
{
    m_store->addProblem(text, file, name);
}

std::optional<StoredProblem> Project::problemToEdit() const
{
    std::vector<StoredProblem> all = m_store->problems();
    if (all.empty())
        return std::nullopt;
    return std::move(all.back());
}

long latestStudyId(const ProjectStore& s)
{
    const auto all = s.studies();
    if (all.empty())
        throw StoreError(s.path() +
                         ": holds no study yet (a study killed before it was recorded leaves the project empty: "
                         "start one with mpctuner study FILE --project " +
                         s.path() + ")");
    return all.back().id;
}

} // namespace mpct
