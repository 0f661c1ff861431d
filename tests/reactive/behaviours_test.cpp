// The behaviours of fig. 3-1 one at a time (thesis ch. 3.2): Calcforce, Halt, Wander, Deciding and
// the suppression node, each fed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sensorplan/core/Angles.h"
#include "sensorplan/reactive/Calcforce.h"
#include "sensorplan/reactive/Deciding.h"
#include "sensorplan/reactive/Halt.h"
#include "sensorplan/reactive/Suppressor.h"
#include "sensorplan/reactive/Wander.h"

namespace sensorplan {
namespace {

Force contactAlong(const Eigen::Vector2d& direction, double magnitude = 5.0) {
    return Calcforce(1.0).step(Eigen::Vector3d(direction.x() * magnitude, direction.y() * magnitude, 0.0));
}

// Setup: Calcforce with a 1 N threshold; readings of 0.6 N, 3 N (with a vertical part of 10 N) and 0.
// Expect: magnitude and direction in the plane only; contact only above the threshold.
GTEST_TEST(Calcforce, GivesMagnitudeDirectionAndContactAboveTheThresholdInThePlane) {
    const Calcforce c(1.0);
    const Force light = c.step(Eigen::Vector3d(0.0, 0.6, 0.0));
    EXPECT_NEAR(light.magnitude, 0.6, 1e-12);
    EXPECT_FALSE(light.contact);
    const Force hard = c.step(Eigen::Vector3d(3.0, 0.0, 10.0));
    EXPECT_NEAR(hard.magnitude, 3.0, 1e-12);
    EXPECT_TRUE(hard.contact);
    EXPECT_NEAR(hard.direction.x(), 1.0, 1e-12);
    EXPECT_NEAR(hard.direction.y(), 0.0, 1e-12);
    const Force none = c.step(Eigen::Vector3d::Zero());
    EXPECT_FALSE(none.contact);
    EXPECT_EQ(none.direction, Eigen::Vector2d::Zero());
    EXPECT_THROW(Calcforce(0.0), std::invalid_argument);
}

// Setup: Halt with a 3-step retreat; a contact pushing along -x, then free readings.
// Expect: the contact step halts (no heading); the 3 steps after head away along -x; then nothing.
GTEST_TEST(Halt, AContactHaltsThenRetreatsAlongTheForce) {
    Halt halt(3);
    const Force free = Calcforce(1.0).step(Eigen::Vector3d::Zero());
    EXPECT_FALSE(halt.step(free).halt);
    const HaltOutput hit = halt.step(contactAlong(Eigen::Vector2d(-1.0, 0.0)));
    EXPECT_TRUE(hit.halt);
    EXPECT_FALSE(hit.away);
    EXPECT_EQ(halt.contacts(), 1);
    for (int k = 0; k < 3; ++k) {
        const HaltOutput o = halt.step(free);
        EXPECT_FALSE(o.halt);
        ASSERT_TRUE(o.away) << "retreat step " << k;
        EXPECT_NEAR(o.away->x(), -1.0, 1e-12);
    }
    EXPECT_FALSE(halt.step(free).away);
    EXPECT_FALSE(halt.retreating());
}

// Setup: a retreat (2 steps) under way along +y when a contact along +x is felt; then free steps;
// then another contact.
// Expect: the contact during the retreat does not halt (the arm keeps moving away) but turns the
// retreat along +x, which still ends on time; the contact after a free step halts again.
GTEST_TEST(Halt, AContactDuringTheRetreatTurnsItWithoutHaltingAgain) {
    Halt halt(2);
    const Force free = Calcforce(1.0).step(Eigen::Vector3d::Zero());
    EXPECT_TRUE(halt.step(contactAlong(Eigen::Vector2d(0.0, 1.0))).halt);
    ASSERT_TRUE(halt.step(free).away);
    const HaltOutput pressed = halt.step(contactAlong(Eigen::Vector2d(1.0, 0.0)));
    EXPECT_FALSE(pressed.halt);
    ASSERT_TRUE(pressed.away);
    EXPECT_NEAR(pressed.away->x(), 1.0, 1e-12);
    EXPECT_FALSE(halt.step(free).away);
    EXPECT_EQ(halt.contacts(), 1);
    EXPECT_TRUE(halt.step(contactAlong(Eigen::Vector2d(1.0, 0.0))).halt);
    EXPECT_EQ(halt.contacts(), 2);
}

// Setup: a contact that lasts well past the 2-step retreat (the motors could not move the arm away).
// Expect: one halt and the 2 retreat steps; then neither halt nor heading while the contact lasts; a
// contact after a free step halts again.
GTEST_TEST(Halt, AContactThatOutlastsTheRetreatDoesNotHaltAgain) {
    Halt halt(2);
    const Force pressed = contactAlong(Eigen::Vector2d(0.0, -1.0));
    const Force free = Calcforce(1.0).step(Eigen::Vector3d::Zero());
    EXPECT_TRUE(halt.step(pressed).halt);
    EXPECT_TRUE(halt.step(pressed).away);
    EXPECT_TRUE(halt.step(pressed).away);
    for (int k = 0; k < 5; ++k) {
        const HaltOutput o = halt.step(pressed);
        EXPECT_FALSE(o.halt) << k;
        EXPECT_FALSE(o.away) << k;
    }
    EXPECT_EQ(halt.contacts(), 1);
    EXPECT_FALSE(halt.step(free).halt);
    EXPECT_TRUE(halt.step(pressed).halt);
    EXPECT_EQ(halt.contacts(), 2);
}

// Setup: Wander, period 1, 16000 headings; the angle's histogram over 16 sectors.
// Expect: unit headings; every sector within 12 % of its share (uniform angle).
GTEST_TEST(Wander, HeadingsAreUnitVectorsWithAUniformAngle) {
    Wander w(7, 1);
    constexpr int kSectors = 16, kDraws = 16000;
    std::vector<int> count(kSectors, 0);
    for (int i = 0; i < kDraws; ++i) {
        const Eigen::Vector2d h = w.step();
        ASSERT_NEAR(h.norm(), 1.0, 1e-12);
        double a = std::atan2(h.y(), h.x());
        if (a < 0) a += kTwoPi;
        ++count[std::min(kSectors - 1, static_cast<int>(a / kTwoPi * kSectors))];
    }
    for (int s = 0; s < kSectors; ++s) EXPECT_NEAR(count[s], kDraws / kSectors, 0.12 * kDraws / kSectors) << s;
}

// Setup: two Wanders with seed 3, one with seed 4; period 5.
// Expect: the same seed gives the same headings; another seed others; a heading holds for 5 steps.
GTEST_TEST(Wander, TheSameSeedRepeatsTheHeadingsAndEachHoldsForItsPeriod) {
    Wander a(3, 5), b(3, 5), c(4, 5);
    bool differs = false;
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector2d ha = a.step(), hb = b.step(), hc = c.step();
        EXPECT_EQ(ha, hb);
        differs = differs || ha != hc;
    }
    EXPECT_TRUE(differs);
    Wander d(9, 5);
    const Eigen::Vector2d first = d.step();
    for (int i = 1; i < 5; ++i) EXPECT_EQ(d.step(), first);
    EXPECT_NE(d.step(), first);
    EXPECT_THROW(Wander(1, 0), std::invalid_argument);
}

// Setup: a suppression node fed (lower, higher) pairs.
// Expect: the higher output replaces the lower when present; the lower passes otherwise; replaced steps counted.
GTEST_TEST(Suppressor, AHigherLayersOutputReplacesALowerOnes) {
    Suppressor<Eigen::Vector2d> s;
    const Eigen::Vector2d low(1.0, 0.0), high(0.0, 1.0);
    EXPECT_EQ(*s.step(low, high), high);
    EXPECT_EQ(*s.step(low, std::nullopt), low);
    EXPECT_EQ(*s.step(std::nullopt, high), high);
    EXPECT_FALSE(s.step(std::nullopt, std::nullopt));
    EXPECT_EQ(s.suppressed(), 1u);
}

// Setup: Deciding with a 4-step memory; a contact whose force points along +x (the surface faces
// +x) with heading (-1, 0.5), then free readings with headings (-1, 0.5), (-1, 0), (0, 1), (-1, 0).
// Expect: while pressed, the heading slides and pushes off (+x and +y); afterwards the part into the
// surface is removed (length kept); straight in becomes the tangent of the side chosen first; a
// heading off the surface passes; after the memory the heading passes unchanged.
GTEST_TEST(Deciding, SlidesAlongATouchedSurfaceInsteadOfPressingOnIt) {
    Deciding d(4);
    const Force touch = contactAlong(Eigen::Vector2d(1.0, 0.0));
    const Force free = Calcforce(1.0).step(Eigen::Vector3d::Zero());
    const HaltOutput none;
    const Eigen::Vector2d in(-1.0, 0.5);
    std::optional<Eigen::Vector2d> out = d.step(in, touch, none);
    ASSERT_TRUE(out);
    EXPECT_GT(out->x(), 0.0);
    EXPECT_GT(out->y(), 0.0);
    EXPECT_NEAR(out->norm(), in.norm(), 1e-12);
    out = d.step(in, free, none);
    ASSERT_TRUE(out);
    EXPECT_NEAR(out->x(), 0.0, 1e-12);
    EXPECT_GT(out->y(), 0.0);
    EXPECT_NEAR(out->norm(), in.norm(), 1e-12);
    out = d.step(Eigen::Vector2d(-1.0, 0.0), free, none);  // straight in: the side chosen above (+y)
    ASSERT_TRUE(out);
    EXPECT_NEAR(out->y(), 1.0, 1e-12);
    EXPECT_EQ(*d.step(Eigen::Vector2d(0.0, 1.0), free, none), Eigen::Vector2d(0.0, 1.0));  // the memory's last step
    EXPECT_FALSE(d.sliding());
    EXPECT_EQ(*d.step(Eigen::Vector2d(-1.0, 0.0), free, none), Eigen::Vector2d(-1.0, 0.0));
    EXPECT_FALSE(d.step(std::nullopt, free, none));
}

// Setup: Halt retreating along +x while Deciding is given a heading along -x.
// Expect: Deciding's output is the retreat heading.
GTEST_TEST(Deciding, KeepsHaltsRetreat) {
    Deciding d(4);
    HaltOutput retreat;
    retreat.away = Eigen::Vector2d(1.0, 0.0);
    const Force free = Calcforce(1.0).step(Eigen::Vector3d::Zero());
    EXPECT_EQ(*d.step(Eigen::Vector2d(-1.0, 0.0), free, retreat), Eigen::Vector2d(1.0, 0.0));
}

}  // namespace
}  // namespace sensorplan
