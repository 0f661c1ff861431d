#pragma once
/// @file Pictures of 2-link arm explorations among disc obstacles (figs. 7-22, 7-23 examples).
#include "sensorplan/eval/DiscWorld.h"
#include "sensorplan/viz/SheetPicture.h"

namespace sensorplan::eval {

/// Picture options that draw @p world's discs and shade the vertices whose pose touches one
/// (DiscWorld::collides). The options keep their own copy of the world.
viz::SheetPictureOptions discPictureOptions(const DiscWorld& world);

}  // namespace sensorplan::eval
