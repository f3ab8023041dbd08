// The one re-certification policy both clients call (session/StudyLaunch.h): which device the
// re-certification models, and what it refuses.
#include "SessionFixtures.h"
#include "session/Devices.h"
#include "session/StudyLaunch.h"
#include "store/StudyRecord.h"

#include <gtest/gtest.h>

using namespace mpct;
using namespace mpct::test;

namespace {

const std::string kResources = std::string(MPCT_SOURCE_DIR) + "/resources/";

/// Counts what the device policy tells.
struct Told final : LaunchObserver {
    int found = 0, calibrations = 0;
    void profileFound(const DeviceProfile&, const std::string&) override { ++found; }
    void calibrating(SolverKind) override { ++calibrations; }
};

/// A small finished fast-solver study of PVTOL, its device modelled by `devices` (none: the model
/// clock's reference costs).
std::unique_ptr<ProjectStore> finishedStudy(const std::string& name, const std::vector<DeviceProfile>& devices)
{
    auto store = ProjectStore::open(freshProjectPath(name), ProjectStore::Mode::Create);
    StudyOptions o = smallStudy(4, 2, 2, 3);
    o.eval.devices = devices;
    StudySession::create(store.get(), exampleText("pvtol.toml"), "pvtol.toml", o)->run(SessionOptions{}, nullptr);
    return store;
}

} // namespace

TEST(RecertifyLaunch, AStudyThatModelledItsDeviceIsRecertifiedOnThisMachinesProfileOfTheNewSolver)
{
    const DeviceProfile fast = readDeviceProfile(kResources + "devices/pvtol.fast.device.toml");
    const DeviceProfile ipopt = readDeviceProfile(kResources + "devices/pvtol.ipopt.device.toml");
    auto store = finishedStudy("recertify_device.mpcproj", {fast});
    RecertifyLaunch r;
    r.studyId = 1; // each call records a new study: name the source
    r.solver = SolverKind::Ipopt;
    r.known = {ipopt}; // this machine's, made earlier in the session: no calibration
    Told told;
    const auto session = startRecertification(*store, r, told);
    EXPECT_EQ(told.found, 1);
    EXPECT_EQ(told.calibrations, 0);
    const EvalOptions& eval = session->options().eval;
    ASSERT_NE(eval.deviceFor(SolverKind::Ipopt), nullptr);
    EXPECT_EQ(*eval.deviceFor(SolverKind::Ipopt), ipopt);
    EXPECT_EQ(session->options().recertified.size(), 1u);
    EXPECT_EQ(session->options().eval.solverKind, SolverKind::Ipopt);

    // A profile the user gives is the one used, and the policy asks nothing.
    DeviceProfile given = ipopt;
    given.name = "the target";
    r.devices = {given};
    Told quiet;
    EXPECT_EQ(startRecertification(*store, r, quiet)->options().eval.deviceFor(SolverKind::Ipopt)->name, "the target");
    EXPECT_EQ(quiet.found + quiet.calibrations, 0);
}

TEST(RecertifyLaunch, AStudyOnTheReferenceClockNeedsNoProfileAndAnUnknownCandidateIsRefused)
{
    auto store = finishedStudy("recertify_reference.mpcproj", {});
    RecertifyLaunch r;
    r.studyId = 1; // each call records a new study: name the source
    r.solver = SolverKind::Ipopt;
    Told told;
    const auto session = startRecertification(*store, r, told);
    EXPECT_TRUE(session->options().eval.devices.empty());
    EXPECT_EQ(told.found + told.calibrations, 0);

    r.candidate = 999;
    try {
        startRecertification(*store, r, told);
        FAIL() << "candidate 999 does not exist";
    } catch (const StoreError& e) {
        EXPECT_NE(std::string(e.what()).find("999"), std::string::npos) << e.what();
    }
}
