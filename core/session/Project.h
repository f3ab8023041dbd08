#pragma once
/// \file Project.h
/// A project file as the clients use it: opened (read-write, else read-only with the reason),
/// created, saved under another name, its problem saved; what it reopens with. The studies and
/// the use cases on them (run, resume, re-certify, simulate, export) take its store.

#include "store/ProjectStore.h"
#include "store/StudyRecord.h"

#include <memory>
#include <optional>
#include <string>

namespace mpct {

class Project {
public:
    /// `path` opened read-write, else read-only (readOnlyReason() says why). Every problem and the
    /// latest study are read and checked first, so that a damaged file is refused whole, naming
    /// where it is damaged (StoreError, std::runtime_error), and nothing of it is shown.
    static std::unique_ptr<Project> open(const std::string& path);
    /// A new, empty project file at `path`.
    static std::unique_ptr<Project> create(const std::string& path);
    /// True if `path` is a project that holds at least one study (false for anything unreadable).
    static bool holdsStudies(const std::string& path);

    /// Everything this project holds copied to `path`, which it is from then on (a kill at any
    /// instant leaves `path` as it was or the whole copy). The file left behind is removed when it
    /// was a placeholder: an untitled-*.mpcproj in `untitledDir`. Throws StoreError.
    void saveAs(const std::string& path, const std::string& untitledDir = {});
    /// `text` stored as the problem the project reopens with.
    void saveProblem(const std::string& text, const std::string& file, const std::string& name);

    /// The problem the project reopens with: the one saved last (by Save, or by the study that ran it).
    std::optional<StoredProblem> problemToEdit() const;
    /// The latest study, as it stands (loadStudyAsItStands), read when the project was opened.
    const std::optional<StudyRecord>& latestStudy() const { return m_latest; }

    const std::string& path() const { return m_store->path(); }
    bool readOnly() const { return !m_store->writable(); }
    const std::string& readOnlyReason() const { return m_readOnlyReason; }
    ProjectStore& store() { return *m_store; }
    const ProjectStore& store() const { return *m_store; }
    /// A connection of its own for a job's thread; the views keep reading through this one.
    std::unique_ptr<ProjectStore> jobConnection() { return m_store->anotherConnection(); }

private:
    explicit Project(std::unique_ptr<ProjectStore> store) : m_store(std::move(store)) {}
    std::unique_ptr<ProjectStore> m_store;
    std::string m_readOnlyReason;
    std::optional<StudyRecord> m_latest;
};

/// The id of `store`'s latest study; throws StoreError saying how to start one when there is none.
long latestStudyId(const ProjectStore& store);

} // namespace mpct
