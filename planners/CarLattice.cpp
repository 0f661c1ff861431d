#include "CarLattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sensorplan/core/Angles.h"

namespace sensorplan {

CarLattice::CarLattice(std::shared_ptr<const JointLattice> lattice, double turningRadius, int turnCells)
    : lattice_(std::move(lattice)), turnCells_(turnCells) {
    if (!lattice_ || lattice_->dof() != 3 || lattice_->limits()[0].continuous || lattice_->limits()[1].continuous ||
        !lattice_->limits()[2].continuous)
        throw std::invalid_argument("CarLattice: needs a lattice of x, y (bounded) and a heading (continuous)");
    if (turnCells < 1)
        throw std::invalid_argument("CarLattice: a quarter turn spans at least one cell (" + std::to_string(turnCells) +
                                    " given)");
    const int headings = lattice_->steps()[2];
    for (int h = 0; h < headings; ++h) {
        const double yaw = lattice_->value(2, h);
        ahead_.push_back({static_cast<int>(std::lround(std::cos(yaw))), static_cast<int>(std::lround(std::sin(yaw)))});
    }
    longestMotion_ = kLongestMotion * std::max({turningRadius, lattice_->spacing(0), lattice_->spacing(1)});
}

void CarLattice::neighbors(VertexId v, std::vector<VertexId>& out) const {
    out.clear();
    std::vector<int> at = lattice_->indices(v);
    const std::vector<int>& steps = lattice_->steps();
    const int headings = steps[2];
    const int h = at[2];
    const auto wrap = [headings](int k) { return ((k % headings) + headings) % headings; };
    const std::array<int, 2> a = ahead_[static_cast<std::size_t>(h)];
    const std::array<int, 2> left = ahead_[static_cast<std::size_t>(wrap(h + 1))];
    const std::array<int, 2> right = ahead_[static_cast<std::size_t>(wrap(h - 1))];
    const int k = turnCells_;
    auto add = [&](int dx, int dy, int heading) {
        const int x = at[0] + dx, y = at[1] + dy;
        if (x < 0 || y < 0 || x >= steps[0] || y >= steps[1]) return;
        const VertexId w = lattice_->id({x, y, wrap(heading)});
        if (w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    };
    // Ahead: straight, then the quarter turns (k steps ahead and k to that side).
    add(a[0], a[1], h);
    add(k * (a[0] + left[0]), k * (a[1] + left[1]), h + 1);
    add(k * (a[0] + right[0]), k * (a[1] + right[1]), h - 1);
    // Back: the reverses of the forward motions that end here (a turn left into heading h began at
    // heading h - 1, k steps back along h and k along h - 1).
    add(-a[0], -a[1], h);
    add(-k * (a[0] + right[0]), -k * (a[1] + right[1]), h - 1);
    add(-k * (a[0] + left[0]), -k * (a[1] + left[1]), h + 1);
}

}  // namespace sensorplan
