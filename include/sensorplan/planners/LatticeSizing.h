#pragma once
/// @file How fine a joint lattice the sensor-based planners build over an OMPL space: the values per
/// joint, chosen from the space as ompl::tools::SelfConfig chooses a range, and the lattice itself,
/// anchored at a start.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSpace.h>
#include <Eigen/Core>

#include "sensorplan/kinematics/JointLimits.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {

class JointLattice;
class JointSpaceMapping;

/// The limits of `steps_per_joint`: values per joint of a lattice.
constexpr int kMinLatticeSteps = 2;
constexpr int kMaxLatticeSteps = 4096;
/// With steps from the space, one lattice edge spans about edgeSegments(joints) of the motion
/// validator's segments (StateSpace::getLongestValidSegmentLength()), so an edge's check tests a
/// few states: kEdgeSegments up to kFineJoints joints, one more segment per joint beyond, at most
/// kMaxEdgeSegments. Coarser with more joints because the vertices within a given number of steps
/// grow as steps^joints, and so does what a search toward the goal must mark: on OMPL's
/// KinematicChainBenchmark horn (docs/PERFORMANCE.md) two segments an edge solved 3-9 links but
/// timed out at 10 (OSP after 57 s, PDFS after 10 min); six solve 10 links in 0.1 s (OSP) and
/// 0.5 s (PDFS) but miss the 3-link horn's passage (no lattice path), as eight do.
constexpr double kEdgeSegments = 2.0;
constexpr std::size_t kFineJoints = 6;
constexpr double kMaxEdgeSegments = 6.0;
/// With steps from the space, no joint gets fewer values than kMinStepsFromSpace up to
/// kManyJoints joints, and no joint fewer than kMinStepsManyJoints beyond (minStepsFromSpace()).
/// With many joints the edge rule asks for few values on the joints whose motion moves little
/// (on a chain, those near its tip), and a floor of 8 there multiplies the lattice by 8 / their
/// values per joint: on OMPL's KinematicChainBenchmark horn it gave the last 7 of 15 joints 8
/// values where the edge rule asks for 2-4, and OSP did not solve 15 links within 10 CPU-s (45 s
/// with focused marking). With floors of 2, 3 and 4 OSP and PDFS solved 13-15 links in 0.1-2.6 s;
/// floors of 5 and 7-12 missed 15 links with OSP (6 solved it, 3.8 s). At 7-12 links a floor of
/// 3 solved too, but moved the times both ways (PDFS 4.8x slower at 7 links and 1.9x at 12, 7x
/// faster at 10), so there the floor stays 8 (docs/PERFORMANCE.md, "The horn at 13-15 links").
constexpr int kMinStepsFromSpace = 8;
constexpr std::size_t kManyJoints = 12;
constexpr int kMinStepsManyJoints = 3;

/// With steps from the space on a car's space (ompl::base::DubinsStateSpace, ReedsSheppStateSpace:
/// x, y, heading), the validity resolution says nothing about how far a car's lattice edge may
/// reach: moving sideways or turning on the spot by any angle costs a Dubins car about 2 pi times
/// its turning radius r (a Reeds-Shepp car 1.6 r and its angle times r), so a tiny move measured as
/// the other spaces measure it asked for 4096 values of x, y and 33 headings. A car's lattice has
/// kCarHeadings headings (quarter turns); a quarter turn goes about kCarSpacing r ahead and aside
/// and spans k cells of x and y (the bounds' extent divided into whole steps), k the fewest that
/// give the smaller extent kCarValuesAcross values (carLatticeSize()); the planners join its
/// vertices by car motions (planners/CarLattice.h: a cell ahead, a quarter turn left or right,
/// and the same backwards), so a quarter turn is one arc of radius r. Where r is small against the
/// world k is 1 (a spacing of about r); on a 10 x 10 world with r = 3 a spacing of r (4 values
/// across) left OSP and P-DFS a lattice without a path where RRTConnect solved Reeds-Shepp, and
/// k = 3 gives 11 values (docs/PERFORMANCE.md, "A small world for a large radius").
/// A forward-only car searched
/// by OSP gets kCarSpacingOffAxis r, headings on the axes turned onto the goal's heading when that is
/// within 0.05 rad of one (SensorBasedPlanner.cpp): the slack lets it drive such a slightly turned
/// turn as an arc and two short straights, where at exactly r it needed a loop. Tried on OMPL's car
/// demo and a room of three boxes (bench/se2_defaults, docs/PERFORMANCE.md): 2 r made Reeds-Shepp
/// paths 1.26x RRTConnect's on the demo but missed the room's 2-wide gaps, 1.5 r missed the demo's
/// passage; r solves both. Dubins: r left the demo's goal (-0.99 pi, 1 r from two walls)
/// unreachable, 1.1 r missed the room's gaps, 1.05 r solves both (and made P-DFS's Reeds-Shepp path
/// on the demo 120 long against 50 at r, so it is kept to the forward-only car).
constexpr int kCarHeadings = 4;
constexpr double kCarSpacing = 1.0;
constexpr double kCarSpacingOffAxis = 1.05;
constexpr int kCarValuesAcross = 10;
/// A car lattice's values per axis: at least kMinCarSteps; at most kMaxCarSteps, and no cell finer
/// than edgeSegments(3) of the validity checker's segments (SE2's translation rule; at least
/// kCarValuesAcross values): a radius tiny against the world then gets quarter turns with straight
/// stretches, and the sizing says so (CarLatticeSize::note). On
/// a 10 x 10 world of three boxes (bench/se2_defaults, small-3-boxes, Reeds-Shepp) a turn apart
/// took OSP 0.22 s at r = 0.03 (334 values across), 3 s at r = 0.01 (1,001 values, 215 MiB) and
/// did not solve within 30 CPU-s at r = 0.001 (4,096 values, the joint lattices' cap: 890 MiB),
/// where RRTConnect took 1-2 ms; at 256 values Dubins took OSP 9 s. The validity resolution's 33
/// values there: 3-24 ms (docs/PERFORMANCE.md, "A small world for a large radius").
constexpr int kMinCarSteps = 3;
constexpr int kMaxCarSteps = 256;

/// A car's lattice over a space (carLatticeSize()).
struct CarLatticeSize {
    std::vector<int> steps;  ///< values of x, y and the heading; empty for a space that is not a car's
    int turnCells = 1;       ///< cells a quarter turn spans ahead and aside (CarLattice)
    std::string refused;     ///< why no car lattice fits: a quarter turn larger than the bounds
    std::string note;        ///< what the sizing capped (a radius tiny against the bounds)
};

/// The car's lattice over @p space (Dubins, Reeds-Shepp) whose quarter turns go @p spacing times
/// the turning radius ahead and aside (kCarSpacing, kCarSpacingOffAxis); steps empty for another
/// space.
CarLatticeSize carLatticeSize(const ompl::base::StateSpacePtr& space, const JointSpaceMapping& mapping, double spacing);

/// The turning radius of a car's space (ompl::base::DubinsStateSpace, ReedsSheppStateSpace),
/// measured with its distance; 0 for any other space.
double carTurningRadius(const ompl::base::StateSpacePtr& space);

/// True when latticeSteps(space, mapping, stepsPerJoint, ...) gives a car's lattice, whose
/// vertices the planners join by car motions (planners/CarLattice.h) instead of joint steps.
bool carLattice(const ompl::base::StateSpacePtr& space, const JointSpaceMapping& mapping, int stepsPerJoint);

/// Validity-checking segments one lattice edge spans on a space of @p joints joints.
double edgeSegments(std::size_t joints);
/// The fewest values per joint with steps from the space on @p joints joints: kMinStepsFromSpace
/// up to kManyJoints, kMinStepsManyJoints beyond.
int minStepsFromSpace(std::size_t joints);

/// The values per joint of a lattice over @p space: @p stepsPerJoint on every joint, or with 0, per
/// joint the spacing at which moving that joint alone from @p at covers about edgeSegments(joints)
/// validity-checking segments of the space's distance, at least minStepsFromSpace(joints) and at most
/// kMaxLatticeSteps values, and fewer on every joint if the lattice's ids would not fit
/// (JointLattice::kIdLimit). A car's space (Dubins, Reeds-Shepp) gets the car's lattice instead
/// (@p carSpacing times the turning radius, kCarHeadings). On OMPL's horn at five widths near the
/// demo's this is the one rule tried that OSP solves at 3-15 links on all of them; uniform lattices
/// of 6 or 8 values sense 2-35x less at 5-12 links but have no path at 3 links and miss some
/// widths at 13-15 (docs/PERFORMANCE.md, "Lattice luck on the horn").
std::vector<int> latticeSteps(const ompl::base::StateSpacePtr& space, const JointSpaceMapping& mapping,
                              int stepsPerJoint, const Eigen::VectorXd& at, double carSpacing = kCarSpacing);

/// The centre of @p limits (0 on continuous joints): where steps are measured without a start.
Eigen::VectorXd limitsCentre(const std::vector<JointLimits>& limits);

/// Why a lattice of @p steps cannot be numbered (ids at or above JointLattice::kIdLimit), naming
/// @p stepsPerJoint; empty when it can.
std::string latticeTooLarge(int stepsPerJoint, const std::vector<int>& steps);

/// The lattice of @p steps over @p mapping's joints. With @p anchor (finite values), shifted so
/// that it is a vertex: continuous joints start their circle of values there; a bounded joint's
/// values keep their spacing but are shifted so one falls on the anchor (the ones outside the
/// bounds dropped), as long as two or more values remain.
/// @throws ompl::Exception, prefixed with @p owner, where JointLattice refuses the lattice
std::shared_ptr<const JointLattice> anchoredLattice(const JointSpaceMapping& mapping, std::vector<int> steps,
                                                    const Eigen::VectorXd* anchor, const std::string& owner);

/// The OMPL planners' `tie_order`: the order in which a lattice lists a vertex's neighbours, which
/// breaks every agent's ties between equally marked neighbours (JointLattice::neighbors).
enum class TieOrder {
    Graph,     ///< joint 0 first, its + step before its - step (JointLattice's own order)
    Straight,  ///< along the straight line in joint space from the start to the goal (JointLattice::alongLine)
    Auto,      ///< straight for P-DFS and DFS on a chain of SO2 joints, graph otherwise (resolveTieOrder)
};
/// The OMPL planners' default: auto (docs/PERFORMANCE.md, "The lattice's tie order"). Why: on OMPL's
/// KinematicChainBenchmark horn (SO2 joints) at 3-15 links and five widths P-DFS senses 0.36x with
/// straight (geometric mean over 65 runs; fewer in 53), a depth-first agent committing along its
/// first choice; OSP's result is mixed there (0.65x over the 65 runs, but more at 5-7 and 15 links
/// of the demo's horn, 0.0297 -> 0.037 CPU s at 7), and on the spaces with a translation (SE2, the
/// Point2D maze) straight made P-DFS sense up to 1.8x more and its raw path in the SE2 room 2x longer.
constexpr TieOrder kDefaultTieOrder = TieOrder::Auto;
/// What @p order means for @p algorithm on @p lattice: Auto gives Straight for P-DFS and DFS when
/// every joint of @p lattice is continuous (SO2), else Graph; Graph and Straight stay.
TieOrder resolveTieOrder(TieOrder order, Algorithm algorithm, const JointLattice& lattice);
/// "graph", "straight", "auto".
const char* toString(TieOrder order);
/// The order named @p name; nothing for any other name.
std::optional<TieOrder> parseTieOrder(const std::string& name);

/// @p lattice with the neighbour order @p order for the query of @p pdef: with TieOrder::Straight and
/// a query of one start and one goal state (a GoalState, or GoalStates holding one state), ordered
/// along the line between their nearest vertices (JointLattice::alongLine); else @p lattice itself
/// (graph order: several goals, a region, a cover problem, no start or goal yet).
std::shared_ptr<const JointLattice> tieOrdered(std::shared_ptr<const JointLattice> lattice, TieOrder order,
                                               const JointSpaceMapping& mapping,
                                               const ompl::base::ProblemDefinition* pdef);

}  // namespace sensorplan
