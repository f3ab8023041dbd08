#pragma once
/// \file StudyRecord.h
/// A study as its rows say, read and checked against the problem it belongs to: what resume,
/// export, list and the workbench work from. A project file is trusted no more than a document:
/// its problem must validate and match its hash, every scenario must have the problem's
/// dimensions and the study's batch layout, every evaluation, candidate and exclusion count must
/// lie in the study's ranges (ProjectStore already checked every payload against its form).
/// A damaged file is refused with a StoreError naming the file, the table and the row, and
/// nothing is written.

#include "problem/Problem.h"
#include "store/ProjectStore.h"

#include <vector>

namespace mpct {

struct StudyRecord {
    StoredStudy study;
    StoredProblem stored;                       ///< the problem's row
    Problem problem;                            ///< its text, validated
    std::vector<std::vector<Scenario>> batches; ///< [nb][nsb]
    std::vector<Candidate> candidates;          ///< as stored (a running study may have none yet)
    std::vector<int> excludedAfterBatch;        ///< [batches done]
};

/// The study's rows, checked. Evaluations are read by evaluations() (resume and the indicator
/// export need them).
StudyRecord loadStudy(const ProjectStore& store, long studyId);

/// Every stored evaluation of the record's study, checked against it.
EvaluationCache loadEvaluations(const ProjectStore& store, const StudyRecord& record);

/// The stored closed loops of `candidate`, checked against the problem.
std::vector<StoredTrajectory> loadTrajectories(const ProjectStore& store, const StudyRecord& record, int candidate);

/// `record` (study `studyId` of `store`), if the study is finished; else throws StoreError.
const StudyRecord& requireFinished(const ProjectStore& store, const StudyRecord& record, long studyId);

/// Candidate `candidate` of `record`, or with candidate < 0 the admissible one of lowest cost;
/// throws StoreError when there is none.
const Candidate& chooseCandidate(const StudyRecord& record, long studyId, int candidate);

} // namespace mpct
