#include "sensorplan/eval/ArmPicture.h"

namespace sensorplan::eval {

viz::SheetPictureOptions discPictureOptions(const DiscWorld& world) {
    viz::SheetPictureOptions options;
    for (const Disc& d : world.discs()) options.discs.push_back({d.centre, d.radius});
    options.collides = [world](const Eigen::VectorXd& q) { return world.collides(q); };
    return options;
}

}  // namespace sensorplan::eval
