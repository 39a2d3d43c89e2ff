// The core's integer geometry (runtime/core/fixed.h) against double-precision references: the
// motion of every agent goes through these, on the host and on the robot alike.
#include "runtime/core/fixed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

namespace fixed = devo::fixed;

constexpr double bau_per_radian = fixed::full_turn / (2 * M_PI);

TEST(Fixed, DivideSmallTruncatesExactlyAsDivision) {
    std::mt19937 random(7);
    std::uniform_int_distribution<std::int32_t> any(-INT32_MAX, INT32_MAX);
    for (std::int32_t d = 1; d <= fixed::small_divisors; ++d) {
        std::vector<std::int32_t> n = {0,     1,  -1,     d - 1,     d,
                                       d + 1, -d, -d - 1, INT32_MAX, -INT32_MAX};
        for (std::int32_t k : {INT32_MAX / d, INT32_MAX / d - 1, 1 << 20}) {
            for (std::int32_t near : {k * d - 1, k * d, k * d + 1}) {
                n.push_back(near);
                n.push_back(-near);
            }
        }
        for (int i = 0; i < 20000; ++i) {
            n.push_back(any(random));
        }
        for (std::int32_t v : n) {
            ASSERT_EQ(fixed::divide_small(v, d), v / d) << v << " / " << d;
        }
    }
}

TEST(Fixed, SineAndCosineFollowTheCircle) {
    // A table built by the 15-round CORDIC, interpolated: within 8 Q15 units (2.5e-4)
    // everywhere, exact at the quarter turns.
    for (std::int32_t a = -fixed::full_turn; a <= fixed::full_turn; a += 7) {
        auto sc = fixed::detail::sine_cosine_q15(a);
        double radians = a / bau_per_radian;
        ASSERT_NEAR(sc.sine, 32767 * std::sin(radians), 8.0) << a;
        ASSERT_NEAR(sc.cosine, 32767 * std::cos(radians), 8.0) << a;
    }
    EXPECT_EQ(fixed::detail::sine_cosine_q15(0).cosine, 32767);
    EXPECT_EQ(fixed::detail::sine_cosine_q15(fixed::full_turn / 4).sine, 32767);
    EXPECT_EQ(fixed::detail::sine_cosine_q15(fixed::half_turn).cosine, -32767);
}

TEST(Fixed, ToPolarGivesAngleAndLength) {
    std::mt19937 random(11);
    std::uniform_int_distribution<std::int32_t> coordinate(-(1 << 27) + 1, (1 << 27) - 1);
    for (int i = 0; i < 20000; ++i) {
        std::int32_t x = coordinate(random) >> (i % 20);
        std::int32_t y = coordinate(random) >> (i % 17);
        if (x == 0 && y == 0) {
            continue;
        }
        fixed::Polar p = fixed::to_polar(x, y);
        double length = std::hypot(double(x), double(y));
        double angle = std::atan2(double(y), double(x)) * bau_per_radian;
        double error = std::remainder(p.angle - angle, double(fixed::full_turn));
        ASSERT_NEAR(error, 0.0, 4.0 + 8192.0 / length) << x << ", " << y;
        ASSERT_NEAR(p.length, length, 2.0 + length * 1e-4) << x << ", " << y;
        ASSERT_GE(p.angle, -fixed::half_turn);
        ASSERT_LT(p.angle, fixed::half_turn);
    }
    EXPECT_EQ(fixed::to_polar(0, 0).length, 0);
    EXPECT_EQ(fixed::to_polar(1000, 0).angle, 0);
    EXPECT_EQ(fixed::to_polar(-1000, 0).angle, -fixed::half_turn);
}

TEST(Fixed, ToPolarEachGivesToPolarsNumbers) {
    // Zeroes, the axes, the extremes and every sign among random vectors of every magnitude,
    // in a count that leaves a part group for the scalar tail.
    std::vector<std::int32_t> x = {0, 0, 1, -1, 0, 0, (1 << 28) - 1, -(1 << 28) + 1, 5, -5};
    std::vector<std::int32_t> y = {0, 1, 0, 0, -1, (1 << 28) - 1, 0, -(1 << 28) + 1, -5, 5};
    std::mt19937 random(13);
    std::uniform_int_distribution<std::int32_t> coordinate(-(1 << 28) + 1, (1 << 28) - 1);
    for (int i = 0; i < 40000; ++i) {
        x.push_back(coordinate(random) >> (i % 29));
        y.push_back(i % 7 == 0 ? 0 : coordinate(random) >> (i % 23));
    }
    x.push_back(3);
    y.push_back(-4);
    ASSERT_NE(x.size() % 8, 0u);
    std::vector<fixed::Vector> in;
    for (std::size_t k = 0; k < x.size(); ++k) {
        in.push_back({x[k], y[k]});
    }
    std::vector<fixed::Polar> each(x.size());
    fixed::to_polar_each(in.data(), each.data(), static_cast<int>(in.size()));
    for (std::size_t k = 0; k < x.size(); ++k) {
        const fixed::Polar one = fixed::to_polar(x[k], y[k]);
        ASSERT_EQ(each[k].angle, one.angle) << x[k] << ", " << y[k];
        ASSERT_EQ(each[k].length, one.length) << x[k] << ", " << y[k];
    }
}

TEST(Fixed, PolarFastAndToPolarInvertEachOther) {
    for (std::int32_t a = -fixed::half_turn; a < fixed::half_turn; a += 97) {
        fixed::Vector v = fixed::polar_fast(a, 30000);
        fixed::Polar p = fixed::to_polar(v.x, v.y);
        EXPECT_NEAR(std::remainder(p.angle - a, double(fixed::full_turn)), 0.0, 4.0) << a;
        EXPECT_NEAR(p.length, 30000, 4.0) << a;
    }
}

} // namespace
