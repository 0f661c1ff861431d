// The registry at the OMPL boundary (issue 24 step 11 item 6): a user's name is looked up without a
// throw (findPlanner; the CLI says the error, naming its option), while allocating an unknown name
// is a setup mistake and throws ompl::Exception, as OMPL's own allocators do; a bad marking given to
// a planner's setter is an ompl::Exception naming the planner, and setParam() refuses it.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "sensorplan/core/Text.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PlannerRegistry.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;

ob::SpaceInformationPtr squareSpace() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    return si;
}

// Setup: every registry name, in another case, and names that are none. Expect the entry of that
// name for each, nullptr for the others: no throw either way.
GTEST_TEST(PlannerRegistry, FindPlannerLooksNamesUpWithoutThrowing) {
    for (const PlannerEntry& e : plannerRegistry()) {
        const PlannerEntry* found = findPlanner(e.name);
        ASSERT_NE(found, nullptr) << e.name;
        EXPECT_EQ(found->name, e.name);
        EXPECT_EQ(findPlanner(toLower(e.name)), found) << e.name;
    }
    for (const std::string none : {"", "Dijkstra", "RRTsideways", "OSP ", "pdfs-forget-"})
        EXPECT_EQ(findPlanner(none), nullptr) << "'" << none << "'";
}

// Setup: allocatePlanner with an unknown name, then a known one in lower case. Expect an
// ompl::Exception (not the CLI's InputError) naming the value and listing the known planners;
// the known one allocated under its registry name.
GTEST_TEST(PlannerRegistry, AllocatingAnUnknownNameIsAnOmplException) {
    const ob::SpaceInformationPtr si = squareSpace();
    try {
        allocatePlanner("RRTsideways", si);
        FAIL() << "allocated an unknown planner";
    } catch (const ompl::Exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'RRTsideways'"), std::string::npos) << what;
        EXPECT_NE(what.find(plannerNameList()), std::string::npos) << what;
    }
    const ob::PlannerPtr osp = allocatePlanner("osp", si);
    ASSERT_NE(osp, nullptr);
    EXPECT_EQ(osp->getName(), "OSP");
}

// Setup: an OSP planner given a misspelt marking through its setter and through setParam(). Expect
// the setter's ompl::Exception naming the planner and quoting the marking table's reason, setParam()
// false, and the marking kept as it was.
GTEST_TEST(PlannerRegistry, ABadMarkingIsRefusedAtTheSetter) {
    OSP p(squareSpace());
    p.setMarking("focused");
    try {
        p.setMarking("focussed");
        FAIL() << "accepted 'focussed'";
    } catch (const ompl::Exception& e) {
        EXPECT_EQ(std::string(e.what()),
                  "OSP: unknown marking 'focussed' (expected incremental, scratch, focused or adaptive)");
    }
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // the refusal's OMPL_ERROR is expected
    EXPECT_FALSE(p.params().setParam("marking", "lazy"));
    ompl::msg::setLogLevel(level);
    EXPECT_EQ(p.params().getParam("marking")->getValue(), "focused");
}

}  // namespace
}  // namespace sensorplan
